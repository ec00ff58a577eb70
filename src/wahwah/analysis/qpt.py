"""Process transfer matrices in the supplement's bases (section "Quantum process tomography").

The 9 x 4 transfer matrix R_pq = Tr[P3_p E(P2_q)] maps the qubit-subspace basis P2
(|0><0|, |1><1|, sx/sqrt2, sy/sqrt2) to the qutrit basis P3; F1 = (R11 + R22 - R31 - R32)/2,
F2 = (R43 + R54)/2 and F_gate = (F1 + F2 + 1)/3.
"""

from __future__ import annotations

import numpy as np

from wahwah.physics.superop import unvec, vec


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
