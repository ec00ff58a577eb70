"""Fits of the simulated Ramsey and Hahn-echo signals (Table S2).

``ramsey_model``: the Ramsey fringe envelope
exp(-tau/T_e - tau^2/T_g^2), the form of the supplement's F2 with a free exponential part, and
T2^Ramsey its 1/e time. ``echo_model``: the echo A exp(-(tau/T2)^n) (n = 1 for white noise, n > 1 where
correlated noise is partly refocused; the signal has no offset by construction), T2^echo
its 1/e time T2.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.experiments.coherence import coherence_signals
from wahwah.physics.device import Transmon


def ramsey_model(t, amp, rate_e, rate_g, f, phi, c):
    """A exp(-rate_e t - rate_g t^2) cos(2 pi f t + phi) + c (t ns, f GHz)."""
    return amp * np.exp(-rate_e * t - rate_g * t**2) * np.cos(2 * np.pi * f * t + phi) + c


def echo_model(t, amp, t2, n):
    """A exp(-(t/T2)^n) (t, T2 in ns)."""
    return amp * np.exp(-((t / t2) ** n))


def one_over_e_time(rate_e: float, rate_g: float) -> float:
    """Root of rate_e t + rate_g t^2 = 1 (ns)."""
    if rate_g <= 1e-30:
        return 1.0 / rate_e
    return (-rate_e + np.sqrt(rate_e**2 + 4 * rate_g)) / (2 * rate_g)


def fit_ramsey(t: np.ndarray, s: np.ndarray, f_guess_GHz: float, t2_guess_ns: float) -> dict:
    """Fit the fringe; returns the parameters, T2 (1/e time, ns), T_e and T_g (ns)."""
    from scipy.optimize import curve_fit  # imported where used (0.3 s per process)

    p0 = [s[0], 0.5 / t2_guess_ns, 0.5 / t2_guess_ns**2, f_guess_GHz, 0.0, 0.0]
    lo = [-2, 0, 0, 0.5 * f_guess_GHz, -np.pi, -0.5]
    hi = [2, np.inf, np.inf, 1.5 * f_guess_GHz, np.pi, 0.5]
    p, _ = curve_fit(ramsey_model, t, s, p0=p0, bounds=(lo, hi), maxfev=20000)
    amp, re, rg, f, phi, c = p
    return {"amp": amp, "rate_e": re, "rate_g": rg, "f_GHz": f, "phi": phi, "c": c,
            "T2_ns": one_over_e_time(re, rg), "Te_ns": 1 / re if re > 0 else np.inf,
            "Tg_ns": 1 / np.sqrt(rg) if rg > 0 else np.inf}


def fit_echo(t: np.ndarray, s: np.ndarray, t2_guess_ns: float) -> dict:
    """Fit the echo decay; T2 (ns) is its 1/e time, n its exponent."""
    from scipy.optimize import curve_fit  # imported where used (0.3 s per process)

    p, _ = curve_fit(echo_model, t, s, p0=[s[0], t2_guess_ns, 1.0],
                     bounds=([-2, 1e-3 * t2_guess_ns, 0.5], [2, 1e3 * t2_guess_ns, 4.0]), maxfev=20000)
    amp, t2, n = p
    return {"amp": amp, "T2_ns": t2, "n": n}


def analyse_coherence(tr: Transmon, signals: dict) -> tuple[pd.DataFrame, dict]:
    """Tidy traces (with fits) and the fitted T2s (us) of ``coherence_signals`` of transmon ``tr``."""
    transmon, f_art = signals["transmon"], signals["f_art_MHz"]
    t_r, s_r, t_e, s_e = (signals[k] for k in ("t_ramsey_ns", "ramsey", "t_echo_ns", "echo"))
    fr = fit_ramsey(t_r, s_r, f_art * 1e-3, 1e3 * tr.T2_ramsey_us)
    fe = fit_echo(t_e, s_e, 1e3 * tr.T2_echo_us)
    frames = [pd.DataFrame({"transmon": transmon, "experiment": "ramsey", "tau_us": t_r * 1e-3, "signal": s_r,
                            "fit": ramsey_model(t_r, *[fr[k] for k in ("amp", "rate_e", "rate_g", "f_GHz", "phi", "c")]),
                            "envelope": fr["amp"] * np.exp(-fr["rate_e"] * t_r - fr["rate_g"] * t_r**2)}),
              pd.DataFrame({"transmon": transmon, "experiment": "echo", "tau_us": t_e * 1e-3, "signal": s_e,
                            "fit": echo_model(t_e, fe["amp"], fe["T2_ns"], fe["n"]),
                            "envelope": echo_model(t_e, fe["amp"], fe["T2_ns"], fe["n"])})]
    result = {"transmon": transmon, "T2_ramsey_us": fr["T2_ns"] * 1e-3, "T2_echo_us": fe["T2_ns"] * 1e-3,
              "ramsey_Te_us": fr["Te_ns"] * 1e-3, "ramsey_Tg_us": fr["Tg_ns"] * 1e-3, "echo_exponent": fe["n"],
              "f_art_MHz": f_art, "T2_ramsey_table_us": tr.T2_ramsey_us, "T2_echo_table_us": tr.T2_echo_us}
    return pd.concat(frames, ignore_index=True), result


def run_coherence(system, transmon: str, half, full, settings: dict) -> tuple[pd.DataFrame, dict]:
    """Simulate Ramsey and echo of ``transmon`` (``coherence_signals``) and fit them."""
    signals = coherence_signals(system, transmon, half, full, settings)
    return analyse_coherence(system.device.transmons[transmon], signals)
