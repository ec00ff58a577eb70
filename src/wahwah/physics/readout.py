"""Dispersive readout of one transmon: the measurement model M_i = sum_j beta_ij Pi_j.

Model (config/README.md, "Readout (issue 9)"):

* Each transmon has its own readout resonator, hanger-coupled to the common feedline.
  The feedline transmission at frequency f with the resonator at f_r is
  S21 = 1 - (kappa_ext / kappa) / (1 + 2 i (f - f_r) / kappa), taken over-coupled
  (kappa_ext = kappa: internal loss neglected, so S21(f_r) = 0).
* The transmon in level j pulls the resonator to f_r,j. Second-order (dispersive)
  perturbation theory of a transmon with g_{j,j+1} = g sqrt(j + 1) gives the partial shifts
  chi_{j,j+1} = g^2 (j + 1) / (f_{j,j+1} - f_bare) and f_r,j = f_bare + chi_{j-1,j} - chi_{j,j+1}
  (chi_{-1,0} = 0), so that f_r,1 - f_r,0 = 2 chi with chi = chi_01 - chi_12 / 2 (Koch et al.
  2007). The device file's f_resonator_GHz is read as f_r,0 (transmon in |0>), its chi_MHz
  as that chi; g and f_bare = f_r,0 + chi_01 follow self-consistently.
* The measurement tone sits at f_r,0 + 2 chi (supplement, "Multiplexed readout"), i.e. on
  the |1>-state resonance. One shot of level j integrates to V = (Re, Im) S21_j plus
  Gaussian noise of standard deviation sigma in each quadrature: the voltage unit is the
  probe amplitude transmitted far from resonance (|S21| -> 1), with the demodulation
  reference in phase with the probe. beta_ij = (Re, Im)_i S21(f_m; f_r,j).
* sigma is fixed by the single-shot fidelity F = 1 - P(1|0) - P(0|1) with the optimal
  threshold along the |0>-|1> separation d: F = erf(d / (2 sqrt(2) sigma)).

The steady state is assumed for the whole integration window: the resonator ring-up
(1/kappa ~ 0.1 us) and relaxation during the 1 us window are not modelled; the fidelity
match puts every such loss into sigma. Frequencies in GHz/MHz as the device file states them.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.special import erf, erfinv

from wahwah.config.configtools import deep_merge
from wahwah.physics.device import TRANSMONS, Device, Transmon

LEVELS = 3  # the measurement model resolves |0>, |1>, |2>
QUADRATURES = ("I", "Q")
READOUT_KEYS = ("f_resonator_GHz", "kappa_MHz", "chi_MHz", "single_shot_fidelity")


@dataclass(frozen=True)
class Resonator:
    """Readout resonator of one transmon: f_r,0 (transmon in |0>, GHz), kappa / 2pi and chi / 2pi (MHz), F."""

    f_resonator_GHz: float
    kappa_MHz: float
    chi_MHz: float
    single_shot_fidelity: float

    @property
    def tone_GHz(self) -> float:
        """Measurement tone f_r,0 + 2 chi (the |1>-state resonance)."""
        return self.f_resonator_GHz + 2e-3 * self.chi_MHz


def resonator_of(raw: dict, transmon: str, bias_point: int) -> Resonator:
    """The ``readout`` block of a validated device mapping (``load_device_file``) at ``bias_point``.

    Raises ValueError naming the keys the device file lacks there.
    """
    if transmon not in TRANSMONS:
        raise ValueError(f"unknown transmon {transmon!r}; allowed: {list(TRANSMONS)}")
    per = raw["bias_points"][str(bias_point)].get(transmon, {})
    merged = deep_merge(raw["transmons"][transmon], per).get("readout", {})
    missing = [k for k in READOUT_KEYS if k not in merged]
    if missing:
        raise ValueError(f"device {raw.get('name', '?')}: transmons.{transmon}.readout at bias point "
                         f"{bias_point} lacks {missing}; give them under transmons.{transmon}.readout "
                         f"or bias_points.{bias_point}.{transmon}.readout")
    return Resonator(*(float(merged[k]) for k in READOUT_KEYS))


@dataclass(frozen=True)
class Dispersive:
    """Dispersive shifts of one transmon-resonator pair (MHz; index j = level).

    partial_chi_MHz[j] = chi_{j,j+1}; pulls_MHz[j] = f_r,j - f_r,0.
    """

    g_MHz: float
    f_bare_GHz: float
    partial_chi_MHz: np.ndarray
    pulls_MHz: np.ndarray


def dispersive_shifts(transmon: Transmon, res: Resonator, levels: int = LEVELS, iterations: int = 50) -> Dispersive:
    """g, the bare resonator and the pulls f_r,j - f_r,0 of ``levels`` transmon levels.

    g^2 from the quoted chi = g^2 [1/(f01 - f_bare) - 1/(f12 - f_bare)], f_bare = f_r,0 + chi_01,
    solved by fixed-point iteration (the correction is chi_01 / (f01 - f_r) ~ 0.2 % here).
    Transition frequencies from the Duffing form f_{j,j+1} = f01 + j * anharmonicity.
    """
    f_tr = 1e3 * (transmon.f01_GHz + np.arange(levels + 1) * 1e-3 * transmon.anharmonicity_MHz)  # MHz
    f_r0 = 1e3 * res.f_resonator_GHz
    bare = f_r0
    for _ in range(iterations):
        denom = 1.0 / (f_tr[0] - bare) - 1.0 / (f_tr[1] - bare)
        g2 = res.chi_MHz / denom
        chi01 = g2 / (f_tr[0] - bare)
        new = f_r0 + chi01
        if abs(new - bare) < 1e-12:
            break
        bare = new
    if g2 <= 0:
        raise ValueError(f"chi = {res.chi_MHz} MHz has the wrong sign for f01 = {transmon.f01_GHz} GHz and "
                         f"f_r = {res.f_resonator_GHz} GHz (no real g)")
    partial = g2 * np.arange(1, levels + 2) / (f_tr - bare)  # chi_{j,j+1}, j = 0..levels
    below = np.concatenate([[0.0], partial[:-1]])  # chi_{j-1,j}
    f_rj = bare + below[:levels] - partial[:levels]
    return Dispersive(float(np.sqrt(g2)), float(bare) * 1e-3, partial[:levels], f_rj - f_rj[0])


def transmission(f_GHz, f_res_GHz, kappa_MHz: float):
    """Hanger S21 of an over-coupled resonator at f_res, probed at f (complex, unit far off resonance)."""
    x = 2e3 * (np.asarray(f_GHz) - np.asarray(f_res_GHz)) / kappa_MHz
    return 1.0 - 1.0 / (1.0 + 1j * x)


def true_beta(transmon: Transmon, res: Resonator) -> np.ndarray:
    """beta (2, 3): rows (I, Q), columns levels 0, 1, 2; probe-amplitude units."""
    pulls = dispersive_shifts(transmon, res).pulls_MHz
    s21 = transmission(res.tone_GHz, res.f_resonator_GHz + 1e-3 * pulls, res.kappa_MHz)
    return np.array([s21.real, s21.imag])


def separation(beta: np.ndarray) -> float:
    """Distance |V(1) - V(0)| of the mean single-shot voltages of |0> and |1>."""
    return float(np.hypot(*(np.asarray(beta)[:, 1] - np.asarray(beta)[:, 0])))


def sigma_for_fidelity(beta: np.ndarray, fidelity: float) -> float:
    """Per-shot, per-quadrature noise sigma giving single-shot fidelity ``fidelity`` in (0, 1] (1: sigma = 0)."""
    if not 0.0 < fidelity <= 1.0:
        raise ValueError(f"single-shot fidelity {fidelity} must lie in (0, 1]")
    if fidelity == 1.0:
        return 0.0
    return separation(beta) / (2.0 * np.sqrt(2.0) * float(erfinv(fidelity)))


def threshold_fidelity(beta: np.ndarray, sigma: float) -> float:
    """1 - P(1|0) - P(0|1) of an optimal threshold along the |0>-|1> axis: erf(d / (2 sqrt(2) sigma))."""
    if sigma == 0.0:
        return 1.0 if separation(beta) > 0 else 0.0
    return float(erf(separation(beta) / (2.0 * np.sqrt(2.0) * sigma)))


def fold_levels(pops: np.ndarray) -> np.ndarray:
    """Populations (..., d >= 3) -> (..., 3): levels above |2> read as |2> (the model resolves three)."""
    pops = np.asarray(pops, dtype=float)
    return np.concatenate([pops[..., :2], pops[..., 2:].sum(axis=-1, keepdims=True)], axis=-1)


@dataclass(frozen=True, eq=False)
class ReadoutModel:
    """<V_i> = sum_j beta_ij P_j, one shot = beta[:, j] + N(0, sigma^2) per quadrature (probe units)."""

    beta: np.ndarray
    sigma: float

    def __post_init__(self):
        beta = np.array(self.beta, dtype=float)
        if beta.shape != (2, LEVELS):
            raise ValueError(f"beta must be (2, {LEVELS}), got {beta.shape}")
        beta.setflags(write=False)
        object.__setattr__(self, "beta", beta)

    @property
    def fidelity(self) -> float:
        """Single-shot |0>/|1> fidelity of this model (optimal threshold)."""
        return threshold_fidelity(self.beta, self.sigma)

    def with_beta(self, beta: np.ndarray) -> "ReadoutModel":
        return replace(self, beta=beta)

    def mean(self, pops: np.ndarray) -> np.ndarray:
        """Mean voltages (..., 2) of populations (..., 3) (levels above 2 folded into 2)."""
        return fold_levels(pops) @ self.beta.T

    def sample(self, pops: np.ndarray, shots: int, rng: np.random.Generator) -> np.ndarray:
        """Voltages (..., 2) averaged over ``shots`` shots: multinomial level counts plus Gaussian noise.

        Exact in distribution (a sum of Gaussians is Gaussian: one draw of sigma / sqrt(shots)).
        """
        shots = int(shots)
        if shots < 1:
            raise ValueError("shots must be >= 1")
        p = np.clip(fold_levels(pops), 0.0, None)
        p = p / p.sum(axis=-1, keepdims=True)
        counts = rng.multinomial(shots, p)
        noise = rng.normal(0.0, self.sigma / np.sqrt(shots), size=p.shape[:-1] + (2,))
        return counts @ self.beta.T / shots + noise

    def single_shots(self, level: int, shots: int, rng: np.random.Generator) -> np.ndarray:
        """``shots`` single-shot voltages (shots, 2) of the pure level ``level``."""
        return self.beta[:, level] + rng.normal(0.0, self.sigma, size=(int(shots), 2))


def model_for(transmon: Transmon, res: Resonator) -> ReadoutModel:
    """The true readout model of one transmon: beta from the resonator, sigma from its fidelity."""
    beta = true_beta(transmon, res)
    return ReadoutModel(beta, sigma_for_fidelity(beta, res.single_shot_fidelity))


def readout_model(device: Device, raw: dict, transmon: str) -> ReadoutModel:
    """The true readout model of ``transmon`` of ``device`` (``raw``: its validated device mapping)."""
    return model_for(device.transmons[transmon], resonator_of(raw, transmon, device.bias_point))
