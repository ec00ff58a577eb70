"""The low-frequency noise's correlation time of a transmon, fitted to one RB measurement.

Table S2's Ramsey and echo times fix the white rate and the low-frequency amplitude for
any correlation time tau_c (``physics.decoherence.correlated_noise_from_table``); what they
leave open is tau_c itself, which sets how much of the dephasing a short RB step sees.
The fit: the tau_c at which the simulated standard-RB error per step equals the measured
one, by linear interpolation of EPS against log(tau_c) between the bracketing scan points.
"""

from __future__ import annotations

import numpy as np


class NoiseFitError(ValueError):
    """The measured EPS lies outside the range the scanned correlation times reach."""


def fit_correlation_time(tau_us: np.ndarray, eps: np.ndarray, target: float) -> float:
    """tau_c (us) with EPS(tau_c) = ``target``: the first crossing of the scan, log-linear between points."""
    tau, eps = np.asarray(tau_us, float), np.asarray(eps, float)
    ok = np.isfinite(tau) & np.isfinite(eps)
    tau, eps = tau[ok], eps[ok]
    order = np.argsort(tau)
    tau, eps = tau[order], eps[order]
    diff = eps - target
    for i in range(len(tau) - 1):
        if diff[i] == 0:
            return float(tau[i])
        if diff[i] * diff[i + 1] < 0:
            x0, x1 = np.log(tau[i]), np.log(tau[i + 1])
            return float(np.exp(x0 + (x1 - x0) * diff[i] / (diff[i] - diff[i + 1])))
    raise NoiseFitError(f"the simulated EPS spans {eps.min():.4g} ... {eps.max():.4g} over tau_c = "
                        f"{tau.min():g} ... {tau.max():g} us and never reaches {target:g}; widen the scan")
