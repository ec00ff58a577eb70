"""Simulated Ramsey and Hahn-echo experiments and their fits (Table S2).

Ramsey: pi/2 - tau - pi/2 with the second pulse's phase advanced by 2 pi f_art tau (an
artificial detuning, as a virtual frame), echo: pi/2 - tau/2 - pi - tau/2 - pi/2; the
pulses are the transmon's own calibrated DRAG pulses. The signal is the difference of
P1 for final phases phi and phi + pi (a population offset from T1 drops out), tau the
total free time in ns.
The fits are in ``wahwah.analysis.coherence``.
"""

from __future__ import annotations

import numpy as np

from wahwah.physics.engine import GateSuperops, OpenSystem, Register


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


def coherence_signals(system: OpenSystem, transmon: str, half: GateSuperops, full: GateSuperops,
                      settings: dict) -> dict:
    """Ramsey and echo signals of one transmon: free times (ns), signals, artificial detuning (MHz).

    ``settings``: points, ramsey_span (window / T2Ramsey of the table), echo_span,
    fringes (artificial-detuning periods across the Ramsey window).
    """
    tr = system.device.transmons[transmon]
    t_r = np.linspace(0.0, settings["ramsey_span"] * 1e3 * tr.T2_ramsey_us, settings["points"])
    f_art = settings["fringes"] / t_r[-1] * 1e3  # MHz
    t_e = np.linspace(0.0, settings["echo_span"] * 1e3 * tr.T2_echo_us, settings["points"])
    return {"transmon": transmon, "t_ramsey_ns": t_r, "ramsey": ramsey(system, transmon, half, t_r, f_art),
            "f_art_MHz": f_art, "t_echo_ns": t_e, "echo": echo(system, transmon, half, full, t_e)}
