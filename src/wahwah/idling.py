"""True idling of one transmon: process transfer matrix, F1 and F2 (supplement, QPT section).

The 9 x 4 transfer matrix R_pq = Tr[P3_p E(P2_q)] maps the qubit-subspace basis P2
(|0><0|, |1><1|, sx/sqrt2, sy/sqrt2) to the qutrit basis P3; F1 = (R11 + R22 - R31 - R32)/2
and F2 = (R43 + R54)/2. E is the ensemble-averaged free evolution in the qubit frame.
The supplement's model: F1 = (1 + exp(-t/T1))/2, F2 = exp(-t/(2 T1)) exp(-t^2/T_phi^2).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .decoherence import gaussian_tphi_us
from .engine import OpenSystem
from .superop import unvec, vec


def _embed(m: np.ndarray, levels: int) -> np.ndarray:
    out = np.zeros((levels, levels), dtype=complex)
    out[: m.shape[0], : m.shape[1]] = m
    return out


def qpt_bases(levels: int) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(input P2 embedded in d levels, output P3 embedded in d levels), as in the supplement."""
    s = 1 / np.sqrt(2)
    p2 = [np.diag([1, 0]), np.diag([0, 1]), s * np.array([[0, 1], [1, 0]]), s * np.array([[0, -1j], [1j, 0]])]
    p3 = [np.diag([1, 0, 0]), np.diag([0, 1, 0]), np.diag([0, 0, 1])]
    for i, j in ((0, 1), (0, 2), (1, 2)):
        x = np.zeros((3, 3), dtype=complex)
        y = np.zeros((3, 3), dtype=complex)
        x[i, j] = x[j, i] = s
        y[i, j], y[j, i] = -1j * s, 1j * s
        p3 += [x, y]
    return [_embed(np.asarray(m, complex), levels) for m in p2], [_embed(m, levels) for m in p3]


def transfer_matrix(channel: np.ndarray, levels: int) -> np.ndarray:
    """R (9, 4) of a superoperator (D, D)."""
    p2, p3 = qpt_bases(levels)
    outs = [unvec(channel @ vec(q)) for q in p2]
    return np.real(np.array([[np.trace(p @ o) for o in outs] for p in p3]))


def f1_f2(r: np.ndarray) -> tuple[float, float]:
    """(F1, F2) of a transfer matrix (supplement, Eq. F_gate = (F1 + F2 + 1)/3)."""
    return 0.5 * (r[0, 0] + r[1, 1] - r[2, 0] - r[2, 1]), 0.5 * (r[3, 2] + r[4, 3])


def idle_fidelities(system: OpenSystem, transmon: str, times_us: np.ndarray) -> pd.DataFrame:
    """Simulated F1, F2, F_gate of true idling and the supplement's model at each time (us)."""
    tr = system.device.transmons[transmon]
    tphi = gaussian_tphi_us(tr)
    rows = []
    for t in times_us:
        channel = system.idle_channel(transmon, 1e3 * t)
        f1, f2 = f1_f2(transfer_matrix(channel, system.levels))
        m1 = 0.5 * (1 + np.exp(-t / tr.T1_us))
        m2 = np.exp(-t / (2 * tr.T1_us) - (t / tphi) ** 2)
        for q, sim, model in (("F1", f1, m1), ("F2", f2, m2), ("F_gate", (f1 + f2 + 1) / 3, (m1 + m2 + 1) / 3)):
            rows.append({"transmon": transmon, "t_idle_us": t, "quantity": q, "simulated": sim, "model": model,
                         "T1_us": tr.T1_us, "Tphi_us": tphi})
    return pd.DataFrame(rows)
