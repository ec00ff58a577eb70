"""Collision map of a chip and pulses that protect several spectators at once (beyond the paper).

Every drive (carrier = its transmon's f01) reaches every other transmon (a *spectator*) through
the feedline. Per (drive, spectator) the spectator's transitions lie delta = f_transition -
f_carrier from the carrier (speed limit 2 pi / |delta| = 1000 / |delta_MHz| ns). The landscape's
probe (:class:`wahwah.control.landscape.Panel` with ``op_b`` that spectator under the drive's
carrier: four pulses, phases phi, 2 phi, ..., spectator in (|0> + i|1>)/sqrt2, max over phi of
the final P2) measures each pulse's leakage of the spectator; a spectator is *endangered* where
DRAG's exceeds ``endangered_P2``. Per (drive, theta) the designs (:data:`FAMILIES`):

* ``drag``: A_m = 0, A and beta calibrated (:func:`wahwah.control.landscape.drag_seed`);
* ``wahwah``: per endangered spectator, the single-modulation Wah-Wah of least max_phi P2 on that
  spectator alone (coarse landscape grid, calibrated once per drive, then Nelder-Mead);
* ``wahwah_multi``: :class:`wahwah.physics.pulses.MultiShape`, one modulation per endangered
  spectator, minimising the max over every spectator of max_phi P2 (A and beta calibrated at
  every point; seeded from each endangered spectator's single optimum, the others' amplitudes 0,
  and from combinations of their grid valleys);
* ``optimal``: the sine-series basis (:mod:`wahwah.control.optimal`) with every spectator's train
  in one smooth max (the endangered first), as played at the AWG clock, started from DRAG and
  from the Wah-Wah design of least max leakage over every spectator.

Both multi-spectator designs watch the spectators that are not endangered too, so that
protecting one neighbour does not push another's leakage up (a single-spectator design
can raise it by orders of magnitude).

The gate-error cap of every design is ``max_gate_error``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from wahwah.control.batch_calibration import calibrate_stack
from wahwah.control.gates import ANGLE_TOLERANCE, gate_errors, rotation_angles
from wahwah.control.landscape import (Panel, drag_seed, envelopes, grid_axes, landscape, leakage, make_panel, point,
                                      train_leakage)
from wahwah.control.optimiser import optimise, valleys
from wahwah.control.optimal import node_grid, optimise as optimise_optimal, played
from wahwah.physics.batched import fast_propagators
from wahwah.physics.device import Device
from wahwah.physics.propagate import node_times
from wahwah.physics.pulses import MHZ_PER_RAD_NS, MultiShape, has_area

FAMILIES = ("drag", "wahwah", "wahwah_multi", "optimal")
TRANSITIONS = ("01", "12")
INFEASIBLE = 10.0  # log10 cost of an invalid point or one outside the bounds


def speed_limit_ns(delta_MHz: float) -> float:
    """2 pi / |delta| in ns (delta / 2 pi in MHz); inf at 0."""
    return 1e3 / abs(delta_MHz) if delta_MHz else float("inf")


def drives(device: Device) -> list[str]:
    """The drives of the chip: one per transmon, named after it (carrier = its f01)."""
    return [k for k in device.names if k in device.couplings]


def transitions(device: Device, drive: str, spectator: str, window_MHz: float) -> list[dict]:
    """The spectator's 0-1 and 1-2 transitions against the drive's carrier: f_GHz, delta_MHz, speed_limit_ns,
    in_window (|delta| <= ``window_MHz``)."""
    t = device.transmons[spectator]
    carrier = device.carrier_GHz(drive)
    out = []
    for name, f in zip(TRANSITIONS, (t.f01_GHz, t.f12_GHz)):
        delta = (f - carrier) * 1e3
        out.append({"transition": name, "f_GHz": float(f), "delta_MHz": float(delta),
                    "speed_limit_ns": speed_limit_ns(delta), "in_window": bool(abs(delta) <= window_MHz)})
    return out


@dataclass(frozen=True)
class Design:
    """A calibrated pulse of one drive: unit ``pulse`` (beta included) times ``amplitude`` (rad/ns).

    ``rate_GSps``: None for the continuous envelope, else the clock it is played at (zero-order hold).
    ``parameters``: its shape's numbers for the tables (A_m, f_m in MHz, beta in ns, A in MHz).
    """

    family: str
    designed_for: tuple
    pulse: object
    amplitude: float
    gate_error: float
    rate_GSps: float | None = None
    parameters: dict | None = None


def unitary(op, design: Design, tg_ns: float, dt_ns: float) -> np.ndarray:
    """Propagator (d, d) of ``design`` on ``op`` (a DrivenTransmon under the drive's carrier)."""
    _, at, h = node_grid(tg_ns, dt_ns, design.rate_GSps)
    wi, wq = (design.amplitude * np.asarray(e)[None] for e in design.pulse.unit_envelopes(at))
    return fast_propagators(op, wi, wq, h)[0]


def spectator_numbers(panel: Panel, design: Design) -> dict:
    """max over the panel's phases of the spectator's final P2 (the train), its phase, the spectator's qubit error
    after one pulse up to a virtual Z (gate error against the identity: phase-independent), and that pulse's
    propagator ``u``."""
    u = unitary(panel.op_b, design, panel.tg_ns, panel.dt_ns)
    p2 = train_leakage(panel, u[None])[0]
    k = int(np.argmax(p2))
    return {"max_P2": float(p2[k]), "phase_of_max_rad": float(panel.phases[k]),
            "spectator_error": float(gate_errors(u, 0.0)), "u": u}


def calibrate_shape(panel: Panel, shape, x0: float = 1.0, beta0: float | None = None) -> dict:
    """A_theta and beta of ``shape`` (its beta ignored) on the drive's gate by
    :func:`wahwah.control.batch_calibration.calibrate_stack` from x0 = A / A_est (A_est area-preserving) and beta0
    (default the panel's beta_start_ns).

    Returns amplitude (rad/ns), x, beta_ns, gate_error, valid (angle within tolerance, gate error within the
    panel's cap, positive area).
    """
    area = shape.area()
    if not has_area(area, panel.tg_ns):
        return {"amplitude": np.nan, "x": np.nan, "beta_ns": np.nan, "gate_error": np.nan, "valid": False}
    est = panel.theta / (panel.lambda1 * area)
    times, h = node_times(panel.tg_ns, panel.dt_ns)
    i, q = (np.asarray(e) for e in shape.with_beta(1.0).unit_envelopes(times))

    def propagate(index, x, beta):
        a = (np.asarray(x, float) * est)[:, None, None]
        return fast_propagators(panel.op_a, a * i[None], a * np.asarray(beta, float)[:, None, None] * q[None], h,
                                qubit_block=True)

    beta0 = panel.beta_start_ns if beta0 is None else beta0
    cal = calibrate_stack(propagate, panel.theta, [x0], [beta0], tol=panel.tol, max_iter=panel.max_iter)
    angle = float(rotation_angles(cal.u)[0])
    error = float(cal.gate_error[0])
    valid = abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta and error <= panel.max_gate_error
    return {"amplitude": float(cal.x[0] * est), "x": float(cal.x[0]), "beta_ns": float(cal.beta_ns[0]),
            "gate_error": error, "valid": bool(valid)}


def shape_design(family: str, designed_for: tuple, shape, cal: dict) -> Design:
    """A :class:`Design` of a calibrated analytic shape (``cal``: :func:`calibrate_shape` or a landscape point)."""
    mods = shape.modulations if isinstance(shape, MultiShape) else ((shape.Am, shape.fm_MHz),)
    params = {"modulations": [[float(a), float(f)] for a, f in mods], "beta_ns": float(cal["beta_ns"]),
              "A_theta_MHz": float(cal["amplitude"]) * MHZ_PER_RAD_NS}
    return Design(family, tuple(designed_for), shape.with_beta(cal["beta_ns"]), float(cal["amplitude"]),
                  float(cal["gate_error"]), None, params)


def drag_design(panel: Panel) -> Design:
    """DRAG (A_m = 0) calibrated as the landscape's A_m = 0 column."""
    r = point(panel, 0.0, 0.0, *drag_seed(panel))
    return shape_design("drag", (), panel.shape(0.0, 0.0), {**r, "amplitude": r["A_theta_MHz"] / MHZ_PER_RAD_NS})


def spectator_grid(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict) -> dict:
    """A landscape ``grid`` (calibrated on the same drive) with max_P2b recomputed on ``panel``'s spectator."""
    out = {k: v.copy() for k, v in grid.items()}
    ok = out["valid"]
    if ok.any():
        A, F = np.meshgrid(np.asarray(Am, float), np.asarray(fm_MHz, float), indexing="ij")
        out["max_P2b"][ok], out["phase_of_max_rad"][ok] = leakage(
            panel, envelopes(panel, A[ok], F[ok]), out["A_theta_MHz"][ok] / MHZ_PER_RAD_NS, out["beta_ns"][ok])
    return out


def wahwah_design(name: str, panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict,
                  settings: dict) -> tuple[Design, list]:
    """(single-modulation Wah-Wah of least max_phi P2 on ``panel``'s spectator ``name`` alone (gate error <= the
    cap): the grid's best allowed point and the optimiser's runs from the deepest valleys; the ``multi_valleys``
    deepest allowed grid valleys (A_m, f_m), the multi-spectator design's seeds)."""
    cap = settings["max_gate_error"]
    g = spectator_grid(panel, Am, fm_MHz, grid)
    A, F = np.meshgrid(Am, fm_MHz, indexing="ij")
    allowed = np.where(g["valid"] & (g["gate_error"] <= cap), g["max_P2b"], np.nan)
    if not np.isfinite(allowed).any():
        raise ValueError("no grid point meets the gate-error cap")
    i, j = np.unravel_index(np.nanargmin(allowed), allowed.shape)
    candidates = [{**{k: g[k][i, j].item() for k in g}, "Am": float(A[i, j]), "fm_MHz": float(F[i, j])}]
    pairs = [(float(A[i, j]), float(F[i, j])) for i, j in valleys(allowed, settings["multi_valleys"])]
    candidates += [r for r in optimise(panel, Am, fm_MHz, g, settings["optimiser_starts"],
                                       settings["optimiser_max_evals"], max_gate_error=cap) if r["feasible"]]
    best = min(candidates, key=lambda r: r["max_P2b"])
    return shape_design("wahwah", (name,), panel.shape(best["Am"], best["fm_MHz"]),
                        {**best, "amplitude": best["A_theta_MHz"] / MHZ_PER_RAD_NS}), pairs


def multi_design(named: dict, singles: list[Design], valleys_: list[list], settings: dict, bounds: dict,
                 guarded: dict | None = None) -> tuple[Design, dict]:
    """Wah-Wah with one modulation per spectator of ``named`` ({name: panel}, one drive) minimising the max over
    them and the spectators of ``guarded`` (further panels of the drive) of max_phi P2.

    Seeds: each spectator's single-modulation optimum (``singles``) with the other amplitudes 0, and every
    combination of one of each spectator's grid valleys (``valleys_``: (A_m, f_m) pairs per spectator).
    Nelder-Mead from the ``multi_starts`` best seeds on log10 of that max over (A_m,j, f_m,j) scaled by the
    grid spacing, within ``bounds`` (the design grid's), A and beta calibrated at every point (warm-started
    from the last feasible one); invalid points and gate errors above the cap cost :data:`INFEASIBLE`.
    Returns (design, {"seeds": count, "best_seed_log10": log10 max of the best seed, "evaluations": n}).
    """
    panels = list(named.values())
    ref = panels[0]
    watched = panels + [p for k, p in (guarded or {}).items() if k not in named]
    cap = settings["max_gate_error"]
    n = len(panels)
    single = np.array([s.parameters["modulations"][0] for s in singles])  # (n, 2)
    lo = np.tile([bounds["Am_min"], bounds["fm_min_MHz"]], n)
    hi = np.tile([bounds["Am_max"], bounds["fm_max_MHz"]], n)
    scale = np.tile([(bounds["Am_max"] - bounds["Am_min"]) / max(bounds["n_Am"] - 1, 1),
                     (bounds["fm_max_MHz"] - bounds["fm_min_MHz"]) / max(bounds["n_fm"] - 1, 1)], n)
    cache: dict = {}
    warm = {"x": singles[0].amplitude / max(_estimate(ref, singles[0].pulse), 1e-300),
            "beta": singles[0].parameters["beta_ns"]}

    def at(z) -> dict:
        key = tuple(np.round(z, 12))
        if key not in cache:
            shape = MultiShape(ref.tg_ns, tuple(map(tuple, np.reshape(z, (n, 2)))), 0.0, ref.sigma_ns,
                               ref.edge_offset)
            cal = calibrate_shape(ref, shape, warm["x"], warm["beta"])
            r = {"cost": INFEASIBLE}
            if cal["valid"] and cal["gate_error"] <= cap:
                design = shape_design("wahwah_multi", (), shape, cal)
                worst = max(spectator_numbers(p, design)["max_P2"] for p in watched)
                r.update(cost=float(np.log10(max(worst, 1e-16))), design=design)
                warm.update(x=cal["x"], beta=cal["beta_ns"])
            cache[key] = r
        return cache[key]

    def cost(y) -> float:
        z = y * scale
        return INFEASIBLE if np.any(z < lo) or np.any(z > hi) else at(z)["cost"]

    seeds = []
    for j in range(n):
        z = single.copy()
        z[np.arange(n) != j, 0] = 0.0
        seeds.append(z.ravel())
    seeds += [np.ravel(c) for c in itertools.product(*[[*v, tuple(single[j])] for j, v in enumerate(valleys_)])]
    seed_costs = [cost(np.clip(z, lo, hi) / scale) for z in seeds]
    order = np.argsort(seed_costs)[: settings["multi_starts"]]
    best_y = np.clip(seeds[order[0]], lo, hi) / scale
    for k in order:
        y0 = np.clip(seeds[k], lo, hi) / scale
        simplex = [y0] + [y0 + 0.5 * np.eye(2 * n)[m] for m in range(2 * n)]
        res = minimize(cost, y0, method="Nelder-Mead", options={"initial_simplex": simplex, "xatol": 1e-3,
                                                                 "fatol": 1e-3, "maxfev": settings["multi_max_evals"]})
        if res.fun < cost(best_y):
            best_y = res.x
    r = at(best_y * scale)
    if "design" not in r:
        raise ValueError("no feasible multi-modulation point")
    d = r["design"]
    return Design(d.family, tuple(named), d.pulse, d.amplitude, d.gate_error, None, d.parameters), {
        "seeds": len(seeds), "best_seed_log10": float(min(seed_costs)), "evaluations": len(cache)}


def _estimate(panel: Panel, shape) -> float:
    """Area-preserving first estimate of A_theta (rad/ns) of ``shape``."""
    return panel.theta / (panel.lambda1 * shape.area())


def optimal_design(named: dict, seeds: list[Design], optimal: dict, rate_GSps: float,
                   guarded: dict | None = None, spectator_error_weight: float = 0.0) -> Design:
    """The sine-series pulse designed for the spectators of ``named`` ({name: panel}, one drive): they and those of
    ``guarded`` in the objective (one smooth max of their trains' P2, plus ``spectator_error_weight`` times their
    qubit errors), from ``seeds`` (projected onto the basis), as played at ``rate_GSps``."""
    panels = list(named.values()) + [p for k, p in (guarded or {}).items() if k not in named]
    best = optimise_optimal(panels[0], optimal, {f"{s.family} {'+'.join(s.designed_for)}": (s.pulse, s.amplitude)
                                                 for s in seeds}, rate_GSps, spectators=tuple(panels[1:]),
                             spectator_error_weight=spectator_error_weight)
    _, held = played(best.pulse, 1.0, rate_GSps)
    coefficients = best.pulse.coefficients * MHZ_PER_RAD_NS
    return Design("optimal", tuple(named), held, 1.0, best.gate_error, rate_GSps,
                  {"I_MHz": coefficients[0].round(9).tolist(), "Q_MHz": coefficients[1].round(9).tolist(),
                   "peak_MHz": best.peak_MHz})


def panels(device: Device, drive: str, tg_ns: float, theta: str, pulses: dict, numerics: dict,
           probe: dict) -> dict[str, Panel]:
    """{spectator: panel} of ``drive`` and every other transmon."""
    return {s: make_panel(device, tg_ns, theta, pulses, numerics, probe, drive=drive, spectator=s)
            for s in device.names if s != drive}


@dataclass
class DriveDesigns:
    """Every design of one (drive, theta), the DRAG leakage per spectator and the endangered spectators (worst
    first); ``info``: the multi-spectator search's seed costs."""

    drive: str
    theta: str
    panels: dict
    designs: list
    drag_P2: dict
    endangered: list
    info: dict


def design_drive(device: Device, drive: str, theta: str, tg_ns: float, pulses: dict, numerics: dict, probe: dict,
                 collisions: dict, design: dict, optimal: dict, rate_GSps: float, log=None) -> DriveDesigns:
    """DRAG, then if a spectator is endangered (DRAG's max_phi P2 > ``collisions['endangered_P2']``) the
    single-spectator Wah-Wah of each endangered one, the multi-modulation Wah-Wah (unless one spectator is
    endangered and its Wah-Wah keeps every spectator within the threshold) and the optimal pulse.

    ``design``: the config's chip.design (grid, optimiser and gate-error cap); ``optimal``: the config's
    ``optimal`` section, with chip.design's optimal_max_iterations and optimal_random_starts.
    """
    pans = panels(device, drive, tg_ns, theta, pulses, numerics, probe)
    drag = drag_design(next(iter(pans.values())))
    drag_p2 = {s: spectator_numbers(p, drag)["max_P2"] for s, p in pans.items()}
    endangered = sorted((s for s, v in drag_p2.items() if v > collisions["endangered_P2"]), key=lambda s: -drag_p2[s])
    designs, info = [drag], {}
    if endangered:
        Am, fm = grid_axes(design["grid"])
        grid = landscape(pans[endangered[0]], Am, fm)  # the calibrations: the same for every spectator
        singles, pairs = zip(*[wahwah_design(s, pans[s], Am, fm, grid, design) for s in endangered])
        designs += singles
        named = {s: pans[s] for s in endangered}
        safe = len(singles) == 1 and max(spectator_numbers(p, singles[0])["max_P2"]
                                         for p in pans.values()) <= collisions["endangered_P2"]
        if not safe:  # one endangered spectator whose Wah-Wah keeps every spectator safe: nothing to add
            multi, info = multi_design(named, list(singles), list(pairs), design, design["grid"], pans)
            designs.append(multi)
        opt = {**optimal, "max_iterations": design["optimal_max_iterations"],
               "random_starts": design["optimal_random_starts"]}
        best = min(designs[1:], key=lambda d: max(spectator_numbers(p, d)["max_P2"] for p in pans.values()))
        designs.append(optimal_design(named, [drag, best], opt, rate_GSps, pans,  # from DRAG and the best Wah-Wah
                                      design["spectator_error_weight"]))
    if log:
        log(f"drive {drive}, theta {theta}: endangered {endangered or '-'}; {len(designs)} designs"
            + (f"; multi-modulation search {info}" if info else ""))
    return DriveDesigns(drive, theta, pans, designs, drag_p2, endangered, info)


def recommend(scores: dict, gate_errors_: dict, max_gate_error: float) -> str:
    """The recommended design label: least ``scores`` (max over spectators of max(max_phi P2, qubit error))
    among labels whose gate error <= ``max_gate_error``; if none meets the cap, least gate error."""
    ok = [k for k in scores if gate_errors_[k] <= max_gate_error and np.isfinite(scores[k])]
    if ok:
        return min(ok, key=lambda k: scores[k])
    return min(scores, key=lambda k: gate_errors_[k])
