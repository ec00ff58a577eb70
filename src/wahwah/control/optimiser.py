"""The Wah-Wah optimiser: least max_phi P2b over (A_m, f_m), with (A_theta, beta) calibrated at every point.

Nelder-Mead on log10(max_phi P2b) from a landscape grid's deepest valleys (:func:`optimise`); every
point is calibrated from the nearest valid grid point (:func:`calibrated_point`).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize

from wahwah.control.landscape import Panel, envelopes, point, worst_leakage, worst_map
from wahwah.physics.pulses import MHZ_PER_RAD_NS


def valleys(values: np.ndarray, count: int) -> list[tuple[int, int]]:
    """Indices of the ``count`` lowest local minima (8-neighbourhood) of a map with NaN holes."""
    v = np.where(np.isfinite(values), values, np.inf)
    padded = np.pad(v, 1, constant_values=np.inf)
    neighbours = np.stack([padded[1 + di: padded.shape[0] - 1 + di, 1 + dj: padded.shape[1] - 1 + dj]
                           for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj])
    minima = np.argwhere(np.isfinite(v) & (v <= neighbours.min(axis=0)))
    minima = sorted(minima.tolist(), key=lambda ij: v[ij[0], ij[1]])
    return [tuple(ij) for ij in minima[:count]]



def _spacing(Am: np.ndarray, fm_MHz: np.ndarray) -> np.ndarray:
    """Grid spacing (A_m, f_m in MHz), the unit of distances on the grid."""
    return np.array([Am[1] - Am[0] if len(Am) > 1 else 0.1, fm_MHz[1] - fm_MHz[0] if len(fm_MHz) > 1 else 5.0])


def calibrated_point(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, am: float, fm: float) -> dict:
    """:func:`point` at (am, fm), calibrated from the nearest valid grid point's (A / A_est, beta)."""
    valid = np.argwhere(grid["valid"])
    if not len(valid):
        raise ValueError("no valid grid point to start from")
    scale = _spacing(Am, fm_MHz)
    nearest = tuple(valid[np.argmin(((Am[valid[:, 0]] - am) / scale[0]) ** 2
                                    + ((fm_MHz[valid[:, 1]] - fm) / scale[1]) ** 2)])
    return point(panel, am, fm, grid["x"][nearest], grid["beta_ns"][nearest])


def optimise(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, starts: int, max_evals: int,
             extra_starts=(), max_gate_error: float | None = None, offsets_MHz=None, log=None) -> list[dict]:
    """Minimise max_phi P2b over (A_m, f_m) with (A_theta, beta) calibrated at every point.

    Nelder-Mead on log10(max_phi P2b), from the ``starts`` deepest grid valleys and from
    ``extra_starts`` ((A_m, f_m) pairs, e.g. Table S3's), within the grid's bounds; each
    point is calibrated from the nearest valid grid point. Invalid points and points with a
    gate error above ``max_gate_error`` (default: the panel's) are rejected. Returns one :func:`point` dict per start
    (with Am, fm_MHz, start_Am, start_fm_MHz and feasible: valid and within the gate-error
    cap), in the order of the starts. ``offsets_MHz`` (delta offsets, MHz): a robust design, minimising instead
    the worst case over them (:func:`worst_leakage`, the key ``worst_P2b``; valleys of :func:`worst_map`).
    """
    lo, hi = np.array([Am.min(), fm_MHz.min()]), np.array([Am.max(), fm_MHz.max()])
    scale = _spacing(Am, fm_MHz)
    cap = panel.max_gate_error if max_gate_error is None else max_gate_error
    target = "max_P2b" if offsets_MHz is None else "worst_P2b"
    cache = {}

    def at(z) -> dict:
        key = tuple(np.round(z, 12))
        if key not in cache:
            r = calibrated_point(panel, Am, fm_MHz, grid, *z)
            if offsets_MHz is not None:
                r["worst_P2b"] = float(worst_leakage(panel, envelopes(panel, [z[0]], [z[1]]),
                                                     [r["A_theta_MHz"] / MHZ_PER_RAD_NS], [r["beta_ns"]],
                                                     offsets_MHz)[0]) if r["valid"] else np.nan
            cache[key] = r
        return cache[key]

    def cost(y) -> float:
        z = y * scale
        if np.any(z < lo) or np.any(z > hi):
            return 10.0
        r = at(z)
        return float(np.log10(max(r[target], 1e-16))) if r["valid"] and r["gate_error"] <= cap else 10.0

    values = grid["max_P2b"] if offsets_MHz is None else worst_map(panel, Am, fm_MHz, grid, offsets_MHz)
    allowed = np.where(grid["gate_error"] <= cap, values, np.nan)
    candidates = [(Am[i], fm_MHz[j]) for i, j in valleys(allowed, starts)] + list(extra_starts)
    results = []
    for z0 in candidates:
        y0 = np.asarray(z0, float) / scale
        simplex = [y0, y0 + [0.5, 0.0], y0 + [0.0, 0.5]]
        res = minimize(cost, y0, method="Nelder-Mead",
                       options={"initial_simplex": simplex, "xatol": 1e-3, "fatol": 1e-3, "maxfev": max_evals})
        z = res.x * scale
        if log:
            log(f"start (A_m, f_m) = ({z0[0]:+.3f}, {z0[1]:.2f} MHz) -> ({z[0]:+.4f}, {z[1]:.3f} MHz): "
                f"log10 {target} = {res.fun:.3f} ({res.nfev} evaluations)")
        results.append({"Am": float(z[0]), "fm_MHz": float(z[1]), "start_Am": float(z0[0]),
                        "start_fm_MHz": float(z0[1]), "feasible": res.fun < 10.0, **at(z)})
    return results
