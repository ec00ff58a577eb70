"""Level populations from averaged readout voltages (supplement, "Extraction of level populations").

* 3 equations: <V_I>, <V_Q> and sum_j P_j = 1 for the three unknowns P_0, P_1, P_2
  (a square system, solved exactly; least squares where it is singular).
* 7 equations: <V_I>, <V_Q> after each of the pre-rotations I, Rx01(pi), Rx12(pi) (taken as
  ideal population maps R_m, so <V_m> = beta R_m P) and the sum rule, by unweighted least
  squares. Voltages are in probe-amplitude units (``physics.readout``), which sets the
  relative weight of the sum rule as in the paper's unweighted inversion.

Both take the calibrated beta (2, 3); neither constrains P_j >= 0 (as the paper).
"""

from __future__ import annotations

import numpy as np

from wahwah.experiments.readout import PRE_ROTATIONS
from wahwah.physics.readout import LEVELS


def design_matrix(beta: np.ndarray, prerotations=("I",)) -> np.ndarray:
    """Rows (V_I, V_Q) of each pre-rotation, then the sum rule: (2 m + 1, 3)."""
    beta = np.asarray(beta, dtype=float)
    rows = [beta @ PRE_ROTATIONS[name] for name in prerotations]
    return np.vstack(rows + [np.ones((1, LEVELS))])


def _solve(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Least-squares solution of a P = [v, 1] for every leading index of v (..., rows - 1)."""
    rhs = np.concatenate([v, np.ones(v.shape[:-1] + (1,))], axis=-1)
    flat = rhs.reshape(-1, rhs.shape[-1]).T
    sol, *_ = np.linalg.lstsq(a, flat, rcond=None)
    return sol.T.reshape(v.shape[:-1] + (LEVELS,))


def extract_populations(v: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """P (..., 3) from voltages (..., 2) = (<V_I>, <V_Q>) and the sum rule (3 equations)."""
    v = np.asarray(v, dtype=float)
    return _solve(design_matrix(beta), v)


def extract_populations_prerotated(v: np.ndarray, beta: np.ndarray, prerotations=("I", "X01", "X12")) -> np.ndarray:
    """P (..., 3) from voltages (..., m, 2) after the pre-rotations (2 m + 1 equations, unweighted)."""
    v = np.asarray(v, dtype=float)
    if v.shape[-2] != len(prerotations):
        raise ValueError(f"{v.shape[-2]} voltage pairs for {len(prerotations)} pre-rotations")
    return _solve(design_matrix(beta, prerotations), v.reshape(v.shape[:-2] + (-1,)))


def threshold_fidelity(shots0: np.ndarray, shots1: np.ndarray) -> tuple[float, float]:
    """(F, threshold) of single shots (n, 2) of |0> and |1>: projected on the line through their means,
    F = 1 - P(1|0) - P(0|1) maximised over the threshold (scanned over every shot's projection)."""
    m0, m1 = shots0.mean(axis=0), shots1.mean(axis=0)
    axis = (m1 - m0) / np.linalg.norm(m1 - m0)
    x0, x1 = (shots0 - m0) @ axis, (shots1 - m0) @ axis
    cuts = np.sort(np.concatenate([x0, x1]))
    err0 = 1.0 - np.searchsorted(np.sort(x0), cuts, side="right") / len(x0)  # |0> above the cut: read as 1
    err1 = np.searchsorted(np.sort(x1), cuts, side="right") / len(x1)  # |1> at or below the cut: read as 0
    f = 1.0 - err0 - err1
    best = int(np.argmax(f))
    return float(f[best]), float(cuts[best])
