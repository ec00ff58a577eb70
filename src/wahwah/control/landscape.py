"""Leakage landscapes: max over phi of P2b against the Wah-Wah modulation (A_m, f_m), Fig. S3.

At every grid point the Q_a pulse is calibrated (A_theta and beta, the criterion of
:func:`wahwah.gates.calibrate`), then four back-to-back Q_a pulses with phases phi, 2 phi,
3 phi, 4 phi (each followed by t_b) act on Q_b, which starts in (|0> + i|1>)/sqrt 2; the
map is the largest final P2b over ``n_phases`` values of phi in [0, 2 pi). One Q_b
propagator per point serves every phase (a drive phase is a frame rotation). Pulses are
calibrated a grid row (fixed A_m, all f_m) at a time, rows from A_m = 0 outward, each
row warm-started by linear extrapolation from the two rows nearer A_m = 0. Points
without a valid pulse (no in-phase area, failed calibration, gate error above
``max_gate_error``) are invalid: NaN.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from wahwah.physics.device import Device
from wahwah.control.gates import ANGLE_TOLERANCE, calibrate, calibrate_batch, internal_leakages, rotation_angles
from wahwah.physics.model import DrivenTransmon, driven_transmon
from wahwah.physics.propagate import embed, node_times, pulse_propagators, train_propagators
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, Shape, has_area


# Leakage probe (Figs. 2, S2, S3): Q_a in |0>, Q_b in (|0> + i|1>)/sqrt2, so P1b = 0.5.
INITIAL_STATES = {
    "qa": np.array([1.0, 0.0]),
    "qb": np.array([1.0, 1.0j]) / np.sqrt(2.0),
}


@dataclass(frozen=True)
class Panel:
    """Everything one landscape panel (bias point, t_g, theta) needs; rad/ns, ns."""

    op_a: DrivenTransmon
    op_b: DrivenTransmon
    lambda1: float
    tg_ns: float
    theta: float
    sigma_ns: float
    edge_offset: bool
    dt_ns: float
    n_pulses: int
    buffer_ns: float
    n_phases: int
    max_gate_error: float
    beta_start_ns: float
    tol: float
    max_iter: int

    def shape(self, Am: float, fm_MHz: float, beta_ns: float = 1.0) -> Shape:
        return Shape(self.tg_ns, Am, fm_MHz, beta_ns, sigma_ns=self.sigma_ns, edge_offset=self.edge_offset)

    @property
    def phases(self) -> np.ndarray:
        """Phase steps phi (rad), n_phases values in [0, 2 pi)."""
        return 2 * np.pi * np.arange(self.n_phases) / self.n_phases


def make_panel(device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, settings: dict) -> Panel:
    """Panel of ``device`` at gate time ``tg_ns`` and angle ``theta`` ('pi' or 'pi/2')."""
    levels = numerics["levels"]
    return Panel(
        op_a=driven_transmon(device, "qa", "qa", levels), op_b=driven_transmon(device, "qb", "qa", levels),
        lambda1=float(device.lambdas("qa", "qa", levels)[0]), tg_ns=float(tg_ns), theta=THETAS[theta],
        sigma_ns=pulses["sigma_over_tg"] * float(tg_ns), edge_offset=pulses["edge_offset"],
        dt_ns=numerics["dt_ns"], n_pulses=settings["n_pulses"], buffer_ns=settings["buffer_ns"],
        n_phases=settings["n_phases"], max_gate_error=settings["max_gate_error"],
        beta_start_ns=settings["beta_start_ns"], tol=settings["calibration_tol"],
        max_iter=settings["max_iterations"])


@dataclass(frozen=True)
class Envelopes:
    """Unit quadratures of B shapes at the Magnus nodes: Omega_I = A i, Omega_Q = A beta q."""

    first_estimate: np.ndarray  # (B,) area-preserving A_theta, rad/ns (NaN: no area)
    i: np.ndarray  # (B, 2, n)
    q: np.ndarray  # (B, 2, n), for beta = 1 ns
    h: float


def envelopes(panel: Panel, Am, fm_MHz) -> Envelopes:
    """Envelopes and first amplitude estimates of the shapes (Am[k], fm_MHz[k]).

    The in-phase area is linear in A_m: area = a0 + A_m (a1(f_m) - a0), a0 and a1 the
    areas of A_m = 0 and A_m = 1 (one quadrature per distinct f_m).
    """
    Am, fm = np.atleast_1d(np.asarray(Am, float)), np.atleast_1d(np.asarray(fm_MHz, float))
    times, h = node_times(panel.tg_ns, panel.dt_ns)
    a0 = panel.shape(0.0, 0.0).area()
    a1 = {f: panel.shape(1.0, f).area() for f in np.unique(fm)}
    area = np.array([a0 + am * (a1[f] - a0) for am, f in zip(Am, fm)])
    first = np.where(has_area(area, panel.tg_ns), panel.theta / (panel.lambda1 * np.where(area > 0, area, 1.0)),
                     np.nan)
    quads = np.array([panel.shape(am, f).unit_envelopes(times) for am, f in zip(Am, fm)])  # (B, 2, 2, n)
    return Envelopes(first, quads[:, 0], quads[:, 1], h)


def propagators(op: DrivenTransmon, env: Envelopes, index, amplitude, beta_ns) -> np.ndarray:
    """Propagators (len(index), d, d) of pulses ``index`` of ``env`` with A (rad/ns) and beta (ns)."""
    a = np.asarray(amplitude, float)[:, None, None]
    b = np.asarray(beta_ns, float)[:, None, None]
    return pulse_propagators(op, a * env.i[index], a * b * env.q[index], env.h)


def leakage(panel: Panel, env: Envelopes, amplitude, beta_ns) -> tuple[np.ndarray, np.ndarray]:
    """(max over phi of the final P2b, the phi of that maximum) of each pulse of ``env``."""
    u_b = propagators(panel.op_b, env, np.arange(len(env.i)), amplitude, beta_ns)
    trains = train_propagators(u_b[:, None], panel.op_b, panel.phases, panel.n_pulses, panel.buffer_ns)
    p2 = np.abs(trains[..., 2, :] @ embed(INITIAL_STATES["qb"], panel.op_b.levels)) ** 2  # (B, n_phases)
    k = np.argmax(p2, axis=1)
    return p2[np.arange(len(p2)), k], panel.phases[k]


FIELDS = ("max_P2b", "phase_of_max_rad", "gate_error", "internal_leakage", "rotation_angle_rad",
          "A_theta_MHz", "A_first_estimate_MHz", "beta_ns", "x", "valid", "converged", "iterations")


def evaluate(panel: Panel, Am, fm_MHz, x0, beta0) -> dict[str, np.ndarray]:
    """Calibrate the pulses (Am[k], fm_MHz[k]) from (x0 = A / A_est, beta0) and find their leakage.

    Returns arrays of :data:`FIELDS`; max_P2b is NaN where the point is invalid.
    """
    env = envelopes(panel, Am, fm_MHz)
    n = len(env.first_estimate)
    out = {k: np.full(n, np.nan) for k in FIELDS}
    out.update(valid=np.zeros(n, bool), converged=np.zeros(n, bool), iterations=np.zeros(n, int))
    ok = np.flatnonzero(np.isfinite(env.first_estimate) & np.isfinite(x0) & np.isfinite(beta0))
    if not len(ok):
        return out
    est = env.first_estimate

    def propagate(index, x, beta):
        k = ok[index]
        return propagators(panel.op_a, env, k, x * est[k], beta)

    cal = calibrate_batch(propagate, panel.theta, np.asarray(x0, float)[ok], np.asarray(beta0, float)[ok],
                          tol=panel.tol, max_iter=panel.max_iter)
    angle = rotation_angles(cal.u)
    _scatter(out, {"gate_error": cal.gate_error, "internal_leakage": internal_leakages(cal.u),
                    "rotation_angle_rad": angle, "A_theta_MHz": cal.x * est[ok] * MHZ_PER_RAD_NS,
                    "A_first_estimate_MHz": est[ok] * MHZ_PER_RAD_NS, "beta_ns": cal.beta_ns, "x": cal.x,
                    "converged": cal.converged, "iterations": cal.iterations}, ok)
    valid = (np.abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta) & (cal.gate_error <= panel.max_gate_error)
    good = ok[valid]
    out["valid"][good] = True
    if len(good):
        sub = Envelopes(est[good], env.i[good], env.q[good], env.h)
        out["max_P2b"][good], out["phase_of_max_rad"][good] = leakage(panel, sub, cal.x[valid] * est[good],
                                                                        cal.beta_ns[valid])
    return out


def _scatter(out: dict, values: dict, index) -> None:
    for key, value in values.items():
        out[key][index] = value


def drag_seed(panel: Panel) -> tuple[float, float]:
    """(A / A_est, beta) of the DRAG pulse by :func:`wahwah.gates.calibrate`: where rows start."""
    shape = panel.shape(0.0, 0.0, panel.beta_start_ns)
    gate = calibrate(panel.op_a, shape, panel.theta, panel.lambda1, panel.dt_ns, tol=panel.tol)
    return gate.amplitude / gate.first_estimate, gate.shape.beta_ns


def grid_axes(settings: dict) -> tuple[np.ndarray, np.ndarray]:
    """(A_m, f_m in MHz) axes of the landscape grid; A_m = 0 is on the grid exactly."""
    Am = np.linspace(settings["Am_min"], settings["Am_max"], settings["n_Am"])
    Am[np.argmin(np.abs(Am))] = 0.0
    return Am, np.linspace(settings["fm_min_MHz"], settings["fm_max_MHz"], settings["n_fm"])


def landscape(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, log=None) -> dict[str, np.ndarray]:
    """Arrays of :data:`FIELDS`, each (len(Am), len(fm_MHz)), over the grid."""
    x_seed, beta_seed = drag_seed(panel)
    grid = {k: np.full((len(Am), len(fm_MHz)), np.nan) for k in FIELDS}
    grid.update(valid=np.zeros(grid["x"].shape, bool), converged=np.zeros(grid["x"].shape, bool),
                iterations=np.zeros(grid["x"].shape, int))
    zero = int(np.argmin(np.abs(Am)))
    order = [zero] + [k for pair in zip(range(zero + 1, len(Am)), range(zero - 1, -1, -1)) for k in pair]
    order += [k for k in range(len(Am)) if k not in order]
    for k in order:
        x0, b0 = np.full(len(fm_MHz), x_seed), np.full(len(fm_MHz), beta_seed)
        if k != zero:  # from the rows nearer A_m = 0: linear extrapolation, else the neighbour
            s = 1 if k > zero else -1
            near = np.array([grid["x"][k - s], grid["beta_ns"][k - s]])
            far = np.array([grid["x"][k - 2 * s], grid["beta_ns"][k - 2 * s]]) if abs(k - zero) >= 2 else near
            guess = np.where(np.isfinite(far), 2 * near - far, near)
            take = np.isfinite(guess[0])
            x0[take], b0[take] = guess[0][take], guess[1][take]
        row = evaluate(panel, np.full(len(fm_MHz), Am[k]), fm_MHz, x0, b0)
        for key in FIELDS:
            grid[key][k] = row[key]
        if log:
            log(f"A_m = {Am[k]:+.3f}: {row['valid'].sum()}/{len(fm_MHz)} valid, "
                f"min max_P2b = {np.nanmin(row['max_P2b']) if row['valid'].any() else np.nan:.3g}, "
                f"iterations {row['iterations'].mean():.1f}")
    return grid


def valleys(values: np.ndarray, count: int) -> list[tuple[int, int]]:
    """Indices of the ``count`` lowest local minima (8-neighbourhood) of a map with NaN holes."""
    v = np.where(np.isfinite(values), values, np.inf)
    padded = np.pad(v, 1, constant_values=np.inf)
    neighbours = np.stack([padded[1 + di: padded.shape[0] - 1 + di, 1 + dj: padded.shape[1] - 1 + dj]
                           for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj])
    minima = np.argwhere(np.isfinite(v) & (v <= neighbours.min(axis=0)))
    minima = sorted(minima.tolist(), key=lambda ij: v[ij[0], ij[1]])
    return [tuple(ij) for ij in minima[:count]]


def point(panel: Panel, Am: float, fm_MHz: float, x0: float, beta0: float) -> dict:
    """:func:`evaluate` of one point, as a dict of scalars."""
    out = evaluate(panel, [Am], [fm_MHz], [x0], [beta0])
    return {k: v[0].item() for k, v in out.items()}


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
             extra_starts=(), max_gate_error: float | None = None, log=None) -> list[dict]:
    """Minimise max_phi P2b over (A_m, f_m) with (A_theta, beta) calibrated at every point.

    Nelder-Mead on log10(max_phi P2b), from the ``starts`` deepest grid valleys and from
    ``extra_starts`` ((A_m, f_m) pairs, e.g. Table S3's), within the grid's bounds; each
    point is calibrated from the nearest valid grid point. Invalid points and points with a
    gate error above ``max_gate_error`` (default: the panel's) are rejected. Returns one :func:`point` dict per start
    (with Am, fm_MHz, start_Am, start_fm_MHz and feasible: valid and within the gate-error
    cap), in the order of the starts.
    """
    lo, hi = np.array([Am.min(), fm_MHz.min()]), np.array([Am.max(), fm_MHz.max()])
    scale = _spacing(Am, fm_MHz)
    cap = panel.max_gate_error if max_gate_error is None else max_gate_error
    cache = {}

    def at(z) -> dict:
        key = tuple(np.round(z, 12))
        if key not in cache:
            cache[key] = calibrated_point(panel, Am, fm_MHz, grid, *z)
        return cache[key]

    def cost(y) -> float:
        z = y * scale
        if np.any(z < lo) or np.any(z > hi):
            return 10.0
        r = at(z)
        return float(np.log10(max(r["max_P2b"], 1e-16))) if r["valid"] and r["gate_error"] <= cap else 10.0

    allowed = np.where(grid["gate_error"] <= cap, grid["max_P2b"], np.nan)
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
                f"log10 max P2b = {res.fun:.3f} ({res.nfev} evaluations)")
        results.append({"Am": float(z[0]), "fm_MHz": float(z[1]), "start_Am": float(z0[0]),
                        "start_fm_MHz": float(z0[1]), "feasible": res.fun < 10.0, **at(z)})
    return results
