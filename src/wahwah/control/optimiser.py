"""The Wah-Wah optimiser: least max_phi P2b over (A_m, f_m), with (A_theta, beta) calibrated at every point.

Nelder-Mead on log10(max_phi P2b) from a landscape grid's deepest valleys (:func:`optimise`); every
point is calibrated from the nearest valid grid point (:func:`calibrated_point`). The Nelder-Mead
runs of all starts (and of several searches on one panel, :func:`optimise_many`) go in lockstep:
each round, the points that every run asks for are calibrated in one batch (:class:`Points`, which
also keeps every point it calibrated). Each run is scipy's Nelder-Mead step for step
(:func:`nelder_mead`), so the batching changes the cost, not the path.
"""

from __future__ import annotations

from typing import Generator

import numpy as np

from wahwah.control.landscape import Panel, envelopes, evaluate, worst_leakage, worst_map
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


class Points:
    """Calibrated points (A_m, f_m) of one panel, computed in batches, kept.

    ``records(zs)`` returns one :func:`wahwah.control.landscape.point`-style dict per (A_m, f_m) of
    ``zs``; the points not yet known are calibrated in one :func:`evaluate` call (and, with
    ``offsets_MHz``, their worst case over the delta offsets, ``worst_P2b``, in one
    :func:`worst_leakage` call). Points are identified by their coordinates rounded to 12 decimals.
    Each calibration starts from the (A / A_est, beta) of the nearest valid point known: grid points
    and, with ``warm`` (the default), the points calibrated so far, which lie much closer along a
    Nelder-Mead run (fewer Newton iterations; the result moves within the calibration tolerance).
    """

    def __init__(self, panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, offsets_MHz=None,
                 warm: bool = True):
        valid = np.argwhere(grid["valid"])
        if not len(valid):
            raise ValueError("no valid grid point to start from")
        self.panel, self.offsets, self.warm = panel, offsets_MHz, warm
        self.scale = _spacing(Am, fm_MHz)
        self.valid = valid
        self.axes = (np.asarray(Am, float)[valid[:, 0]], np.asarray(fm_MHz, float)[valid[:, 1]])
        self.seeds = (grid["x"][valid[:, 0], valid[:, 1]], grid["beta_ns"][valid[:, 0], valid[:, 1]])
        self.known: dict[tuple, dict] = {}

    def records(self, zs) -> list[dict]:
        keys = [tuple(np.round(np.asarray(z, float), 12)) for z in zs]
        new = list(dict.fromkeys(k for k in keys if k not in self.known))
        if new:
            z = np.array([np.asarray(zs[keys.index(k)], float) for k in new])
            nearest = np.argmin(((self.axes[0][None] - z[:, :1]) / self.scale[0]) ** 2
                                + ((self.axes[1][None] - z[:, 1:]) / self.scale[1]) ** 2, axis=1)
            out = evaluate(self.panel, z[:, 0], z[:, 1], self.seeds[0][nearest], self.seeds[1][nearest])
            if self.offsets is not None:
                out["worst_P2b"] = np.full(len(z), np.nan)
                good = np.flatnonzero(out["valid"])
                if len(good):
                    out["worst_P2b"][good] = worst_leakage(self.panel, envelopes(self.panel, z[good, 0], z[good, 1]),
                                                           out["A_theta_MHz"][good] / MHZ_PER_RAD_NS,
                                                           out["beta_ns"][good], self.offsets)
            for j, k in enumerate(new):
                self.known[k] = {key: value[j].item() for key, value in out.items()}
            good = np.flatnonzero(out["valid"])
            if self.warm and len(good):
                self.axes = tuple(np.concatenate([a, z[good, i]]) for i, a in enumerate(self.axes))
                self.seeds = (np.concatenate([self.seeds[0], out["x"][good]]),
                              np.concatenate([self.seeds[1], out["beta_ns"][good]]))
        return [self.known[k] for k in keys]


def calibrated_point(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, am: float, fm: float) -> dict:
    """:func:`wahwah.control.landscape.point` at (am, fm), calibrated from the nearest valid grid point's
    (A / A_est, beta)."""
    return Points(panel, Am, fm_MHz, grid, warm=False).records([(am, fm)])[0]


class _Stop(Exception):
    """The evaluation budget is spent (scipy's _MaxFuncCallError)."""


def nelder_mead(simplex, xatol: float, fatol: float, maxfev: int) -> Generator[np.ndarray, float, tuple]:
    """scipy.optimize.minimize(method="Nelder-Mead") with ``initial_simplex``, no bounds, not adaptive, as a generator.

    Yields every point to evaluate and is sent its cost; returns (x, fun, nfev) as scipy's result
    (the same steps, the same stopping rules, the same handling of the evaluation budget), so that
    the evaluations of many runs can be batched.
    """
    rho, chi, psi, sigma = 1.0, 2.0, 0.5, 0.5
    sim = np.array(simplex, dtype=float)
    n = sim.shape[1]
    fsim = np.full(n + 1, np.inf)
    nfev = 0

    def budget():
        nonlocal nfev
        if nfev >= maxfev:
            raise _Stop
        nfev += 1

    try:
        for k in range(n + 1):
            budget()
            fsim[k] = yield sim[k].copy()
    except _Stop:
        pass
    for _ in range(2):  # scipy sorts twice
        order = np.argsort(fsim)
        sim, fsim = np.take(sim, order, 0), np.take(fsim, order, 0)
    while nfev < maxfev:
        try:
            if np.max(np.abs(sim[1:] - sim[0])) <= xatol and np.max(np.abs(fsim[0] - fsim[1:])) <= fatol:
                break
            xbar = np.add.reduce(sim[:-1], 0) / n
            xr = (1 + rho) * xbar - rho * sim[-1]
            budget()
            fxr = yield xr
            shrink = False
            if fxr < fsim[0]:
                xe = (1 + rho * chi) * xbar - rho * chi * sim[-1]
                budget()
                fxe = yield xe
                sim[-1], fsim[-1] = (xe, fxe) if fxe < fxr else (xr, fxr)
            elif fxr < fsim[-2]:
                sim[-1], fsim[-1] = xr, fxr
            elif fxr < fsim[-1]:  # outside contraction
                xc = (1 + psi * rho) * xbar - psi * rho * sim[-1]
                budget()
                fxc = yield xc
                if fxc <= fxr:
                    sim[-1], fsim[-1] = xc, fxc
                else:
                    shrink = True
            else:  # inside contraction
                xcc = (1 - psi) * xbar + psi * sim[-1]
                budget()
                fxcc = yield xcc
                if fxcc < fsim[-1]:
                    sim[-1], fsim[-1] = xcc, fxcc
                else:
                    shrink = True
            if shrink:
                for j in range(1, n + 1):
                    sim[j] = sim[0] + sigma * (sim[j] - sim[0])
                    budget()
                    fsim[j] = yield sim[j].copy()
        except _Stop:
            pass
        order = np.argsort(fsim)
        sim, fsim = np.take(sim, order, 0), np.take(fsim, order, 0)
    return sim[0], float(np.min(fsim)), nfev


def lockstep(runs: list, costs) -> list:
    """Drive the :func:`nelder_mead` generators ``runs`` together: each round, ``costs(requests)`` gets the
    (run index, point) of every live run and returns their costs. Returns each run's (x, fun, nfev)."""
    results: list = [None] * len(runs)
    pending = {}
    for i, run in enumerate(runs):
        try:
            pending[i] = next(run)
        except StopIteration as stop:
            results[i] = stop.value
    while pending:
        items = list(pending.items())
        for (i, _), value in zip(items, costs(items)):
            try:
                pending[i] = runs[i].send(value)
            except StopIteration as stop:
                results[i] = stop.value
                del pending[i]
    return results


def optimise_many(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, searches: list[dict],
                  max_evals: int, offsets_MHz=None, log=None, points: Points | None = None) -> list[list[dict]]:
    """Several :func:`optimise` searches on one panel, every Nelder-Mead run of all of them in lockstep.

    ``searches``: dicts with ``starts``, ``extra_starts`` and ``max_gate_error`` (None: the panel's),
    the arguments of :func:`optimise`; ``points``: a :class:`Points` to share (with the same
    ``offsets_MHz``). Returns :func:`optimise`'s list for each search, and logs its lines in order.
    """
    lo, hi = np.array([Am.min(), fm_MHz.min()]), np.array([Am.max(), fm_MHz.max()])
    points = points or Points(panel, Am, fm_MHz, grid, offsets_MHz)
    scale = points.scale
    target = "max_P2b" if offsets_MHz is None else "worst_P2b"
    values = grid["max_P2b"] if offsets_MHz is None else worst_map(panel, Am, fm_MHz, grid, offsets_MHz)
    caps, starts, counts = [], [], []
    for s in searches:
        cap = panel.max_gate_error if s.get("max_gate_error") is None else s["max_gate_error"]
        allowed = np.where(grid["gate_error"] <= cap, values, np.nan)
        z0s = [(Am[i], fm_MHz[j]) for i, j in valleys(allowed, s.get("starts", 0))] + list(s.get("extra_starts", ()))
        caps += [cap] * len(z0s)
        starts += z0s
        counts.append(len(z0s))
    runs = []
    for z0 in starts:
        y0 = np.asarray(z0, float) / scale
        runs.append(nelder_mead([y0, y0 + [0.5, 0.0], y0 + [0.0, 0.5]], 1e-3, 1e-3, max_evals))

    def costs(items):
        zs = [y * scale for _, y in items]
        inside = [not (np.any(z < lo) or np.any(z > hi)) for z in zs]
        recs = iter(points.records([z for z, ok in zip(zs, inside) if ok]))
        out = []
        for (i, _), ok in zip(items, inside):
            r = next(recs) if ok else None
            out.append(float(np.log10(max(r[target], 1e-16))) if ok and r["valid"] and r["gate_error"] <= caps[i]
                       else 10.0)
        return out

    results = lockstep(runs, costs)
    finals = points.records([x * scale for x, _, _ in results])
    flat = []
    for z0, (x, fun, nfev), rec in zip(starts, results, finals):
        z = x * scale
        if log:
            log(f"start (A_m, f_m) = ({z0[0]:+.3f}, {z0[1]:.2f} MHz) -> ({z[0]:+.4f}, {z[1]:.3f} MHz): "
                f"log10 {target} = {fun:.3f} ({nfev} evaluations)")
        flat.append({"Am": float(z[0]), "fm_MHz": float(z[1]), "start_Am": float(z0[0]),
                     "start_fm_MHz": float(z0[1]), "feasible": fun < 10.0, **rec})
    bounds = np.cumsum([0] + counts)
    return [flat[a:b] for a, b in zip(bounds[:-1], bounds[1:])]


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
    search = {"starts": starts, "extra_starts": extra_starts, "max_gate_error": max_gate_error}
    return optimise_many(panel, Am, fm_MHz, grid, [search], max_evals, offsets_MHz, log)[0]
