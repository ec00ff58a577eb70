"""Stroboscopic level populations during a train of Q_a pulses (Figs. 2 and S2).

Pulse j = 1..n has drive phase j*phi and is followed by a buffer t_b. Both transmons
evolve under the Q_a carrier; since the Hamiltonian is a sum of single-transmon terms
and both start in product states, each transmon is propagated on its own.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.control.landscape import INITIAL_STATES
from wahwah.physics.model import DrivenTransmon
from wahwah.physics.propagate import cumulative, embed, idle, n_steps, step_propagators, with_phase
from wahwah.physics.pulses import Shape


def population_traces(op: DrivenTransmon, shape: Shape, amplitude: float, phase_step_rad: float,
                      n_pulses: int, buffer_ns: float, dt_ns: float, psi0: np.ndarray):
    """Times (ns) and level populations (n_t, d) of one transmon through the pulse train.

    Sampled at every Magnus step of each pulse and at the same spacing in each buffer.
    """
    steps = step_propagators(op, shape, amplitude, dt_ns)
    inside = cumulative(steps)
    t_pulse = (np.arange(len(steps)) + 1) * (shape.tg_ns / len(steps))
    n_wait = n_steps(buffer_ns, dt_ns) if buffer_ns > 0 else 0
    t_wait = (np.arange(n_wait) + 1) * (buffer_ns / max(n_wait, 1))
    waits = np.array([idle(op, t) for t in t_wait]).reshape(n_wait, op.levels, op.levels)
    times, states = [0.0], [psi0]
    psi, t0 = psi0, 0.0
    for j in range(1, n_pulses + 1):
        during = with_phase(inside, j * phase_step_rad) @ psi
        times.extend(t0 + t_pulse)
        states.extend(during)
        psi, t0 = during[-1], t0 + shape.tg_ns
        if n_wait:
            after = waits @ psi
            times.extend(t0 + t_wait)
            states.extend(after)
            psi, t0 = after[-1], t0 + buffer_ns
    return np.array(times), np.abs(np.array(states)) ** 2


def traces_frame(pair: dict[str, DrivenTransmon], shape: Shape, amplitude: float, phase_step_rad: float,
                 n_pulses: int, buffer_ns: float, dt_ns: float, envelope: str) -> pd.DataFrame:
    """Tidy populations of both transmons: t_ns, envelope, qubit, level, population."""
    frames = []
    for name, op in pair.items():
        psi0 = embed(INITIAL_STATES[name], op.levels)
        t, pops = population_traces(op, shape, amplitude, phase_step_rad, n_pulses, buffer_ns, dt_ns, psi0)
        for level in range(op.levels):
            frames.append(pd.DataFrame({"t_ns": t, "envelope": envelope, "qubit": name,
                                        "level": level, "population": pops[:, level]}))
    return pd.concat(frames, ignore_index=True)
