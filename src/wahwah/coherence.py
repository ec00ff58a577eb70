"""Simulated Ramsey and Hahn-echo experiments and their fits (Table S2).

Ramsey: pi/2 - tau - pi/2 with the second pulse's phase advanced by 2 pi f_art tau (an
artificial detuning, as a virtual frame), echo: pi/2 - tau/2 - pi - tau/2 - pi/2; the
pulses are the transmon's own calibrated DRAG pulses. The signal is the difference of
P1 for final phases phi and phi + pi (a population offset from T1 drops out), tau the
total free time in ns.

Fits (``ramsey_model``, ``echo_model``): the Ramsey fringe envelope
exp(-tau/T_e - tau^2/T_g^2), the form of the supplement's F2 with a free exponential part, and
T2^Ramsey its 1/e time; the echo A exp(-(tau/T2)^n) (n = 1 for white noise, n > 1 where
correlated noise is partly refocused; the signal has no offset by construction), T2^echo
its 1/e time T2.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit

from .engine import GateSuperops, OpenSystem, Register


def ground(levels: int) -> np.ndarray:
    s = np.zeros(levels, dtype=complex)
    s[0] = 1.0
    return s


def _p1_pair(system: OpenSystem, transmon: str, build, final: GateSuperops, phase: float) -> float:
    """P1(phase) - P1(phase + pi) after ``build(register)`` and the final pi/2."""
    out = []
    for extra in (0.0, np.pi):
        reg = build(Register(system, {transmon: ground(system.levels)}))
        out.append(np.real(reg.pulse(final, phase + extra).rho(transmon)[1, 1]))
    return out[0] - out[1]


def ramsey(system: OpenSystem, transmon: str, half: GateSuperops, taus_ns: np.ndarray,
           f_art_MHz: float) -> np.ndarray:
    """Ramsey fringe signal at each free time (ns)."""
    return np.array([_p1_pair(system, transmon, lambda r, t=t: r.pulse(half).idle(t), half,
                              2 * np.pi * f_art_MHz * 1e-3 * t) for t in taus_ns])


def echo(system: OpenSystem, transmon: str, half: GateSuperops, full: GateSuperops,
         taus_ns: np.ndarray) -> np.ndarray:
    """Hahn-echo signal at each total free time (ns); the pi pulse about x."""
    return np.array([_p1_pair(system, transmon, lambda r, t=t: r.pulse(half).idle(t / 2).pulse(full).idle(t / 2),
                              half, 0.0) for t in taus_ns])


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
    p, _ = curve_fit(echo_model, t, s, p0=[s[0], t2_guess_ns, 1.0],
                     bounds=([-2, 1e-3 * t2_guess_ns, 0.5], [2, 1e3 * t2_guess_ns, 4.0]), maxfev=20000)
    amp, t2, n = p
    return {"amp": amp, "T2_ns": t2, "n": n}


def coherence_experiments(system: OpenSystem, transmon: str, half: GateSuperops, full: GateSuperops,
                          settings: dict) -> tuple[pd.DataFrame, dict]:
    """Ramsey and echo of one transmon: tidy traces (with fits) and the fitted T2s (us).

    ``settings``: points, ramsey_span (window / T2Ramsey of the table), echo_span,
    fringes (artificial-detuning periods across the Ramsey window).
    """
    tr = system.device.transmons[transmon]
    t2r, t2e = 1e3 * tr.T2_ramsey_us, 1e3 * tr.T2_echo_us
    t_r = np.linspace(0.0, settings["ramsey_span"] * t2r, settings["points"])
    f_art = settings["fringes"] / t_r[-1] * 1e3  # MHz
    t_e = np.linspace(0.0, settings["echo_span"] * t2e, settings["points"])
    s_r = ramsey(system, transmon, half, t_r, f_art)
    s_e = echo(system, transmon, half, full, t_e)
    fr = fit_ramsey(t_r, s_r, f_art * 1e-3, t2r)
    fe = fit_echo(t_e, s_e, t2e)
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
