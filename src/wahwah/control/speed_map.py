"""Speed-limit map: the shortest t_g at which DRAG and optimised Wah-Wah Q_a pulses meet thresholds, vs delta.

For each delta = f12_b - f01_a (Q_b's f01 moved, everything else as at the chosen bias
point) and each t_g of a grid, the Q_a pulse is calibrated as in Fig. S3 (A_theta and
beta free, gate error up to a virtual Z) and probed with the landscape's leakage test
(``n_pulses`` Q_a pulses with phases phi, 2 phi, ...; max over phi of the final P2b).
A pulse *meets* the thresholds where max_phi P2b <= ``max_P2b`` and its gate error <=
``max_gate_error``.

* DRAG (A_m = 0) is evaluated at every t_g of the grid (a full scan: its leakage is not
  monotone in t_g, it oscillates with period ~ 2 pi / |delta| and meets only in narrow
  windows around its zeros).
* Wah-Wah: the coarse landscape grid (A_m, f_m) at that t_g, then, unless a grid point
  already meets, the landscape's Nelder-Mead optimiser from the deepest allowed valleys
  (gate error capped at ``max_gate_error``). The DRAG pulse is a Wah-Wah pulse (A_m = 0)
  and a candidate too, so Wah-Wah is never worse than DRAG at the same t_g. Along t_g
  the search stops at the first t_g that meets (``search: scan``, exact on the grid up
  to the optimiser finding the optimum) or bisects (``search: bisect``, which assumes
  that once Wah-Wah meets it meets at every longer t_g).

The calibration of a Q_a pulse does not depend on Q_b, hence not on delta: the DRAG
pulse and the landscape grid are calibrated once per (t_g, theta) and only the Q_b
leakage is recomputed for each delta.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from wahwah.config.configtools import ConfigError, key_path
from wahwah.physics.device import Device, resolve

# The simulation (wahwah.control.landscape, which pulls in scipy) is imported where it is used:
# the workflow imports this module at parse time for the grids and checks, which stay cheap.
MHZ_PER_RAD_NS = 1e3 / (2 * np.pi)  # Omega / 2pi in MHz per rad/ns (as wahwah.physics.pulses)
if TYPE_CHECKING:
    from wahwah.control.landscape import Panel

ROW_FIELDS = ("delta_MHz", "theta", "tg_ns", "envelope", "max_P2b", "gate_error", "meets", "source", "Am",
              "fm_MHz", "beta_ns", "A_theta_MHz", "speed_limit_ns")
ROUND = 9  # decimals of grid values (MHz, ns): equal values compare equal
PROBE_KEYS = ("n_phases", "n_pulses", "buffer_ns", "beta_start_ns", "max_gate_error", "calibration_tol",
              "max_iterations")  # of the config's `landscape` section: the Fig. S3 leakage probe
PULSE_KEYS = ("sigma_over_tg", "edge_offset")  # of `pulses`: the envelope


def probe_settings(landscape_section: dict) -> dict:
    """The leakage probe and calibration settings of the config's ``landscape`` section (not its grid)."""
    return {k: landscape_section[k] for k in PROBE_KEYS}


def pulse_settings(pulses_section: dict) -> dict:
    """The envelope settings of the config's ``pulses`` section (not Table S3)."""
    return {k: pulses_section[k] for k in PULSE_KEYS}


def bias_point_deltas(device_raw: dict) -> dict[int, float]:
    """delta / 2pi (MHz) of every bias point of a validated device mapping."""
    return {int(b): resolve(device_raw, int(b)).delta_MHz() for b in sorted(device_raw["bias_points"], key=int)}


def check_settings(settings: dict, device_raw: dict, where=lambda parts: "<config>") -> None:
    """Cross-checks the schema cannot make; ConfigError names the file (``where(parts)``) and key."""
    def fail(parts, message):
        raise ConfigError(f"{where(parts)}: key '{key_path(parts)}': {message}")

    known = sorted(int(b) for b in device_raw["bias_points"])
    if settings["bias_point"] not in known:
        fail(["speed_map", "bias_point"], f"bias point {settings['bias_point']} is not in the device file; "
             f"allowed: {known}")
    for name in ("delta_MHz", "tg_ns"):
        if settings[name]["max"] < settings[name]["min"]:
            fail(["speed_map", name, "max"], f"must not be below {name}.min = {settings[name]['min']}")
    grid = settings["landscape"]
    if grid["fm_max_MHz"] <= grid["fm_min_MHz"]:
        fail(["speed_map", "landscape", "fm_max_MHz"], f"must exceed fm_min_MHz = {grid['fm_min_MHz']}")
    if settings["chunks"] > len(delta_grid(settings)):
        fail(["speed_map", "chunks"], f"{settings['chunks']} chunks for {len(delta_grid(settings))} delta values; "
             "allowed: at most one chunk per delta")


def detuned(device: Device, delta_MHz: float) -> Device:
    """``device`` with Q_b's f01 moved so that f12_b - f01_a = ``delta_MHz``; all else unchanged."""
    qa, qb = device.transmons["qa"], device.transmons["qb"]
    f01 = qa.f01_GHz + (float(delta_MHz) - qb.anharmonicity_MHz) * 1e-3
    return dataclasses.replace(device, transmons={**device.transmons, "qb": dataclasses.replace(qb, f01_GHz=f01)})


def speed_limit_ns(delta_MHz) -> np.ndarray:
    """2 pi / |delta| in ns (delta / 2 pi in MHz); inf at delta = 0."""
    d = np.abs(np.asarray(delta_MHz, float))
    with np.errstate(divide="ignore"):
        return np.where(d > 0, 1e3 / np.where(d > 0, d, 1.0), np.inf)


def axis(spec: dict) -> np.ndarray:
    """Values min, min + step, ... <= max (inclusive within 1e-9 of a step), rounded."""
    n = int(np.floor((spec["max"] - spec["min"]) / spec["step"] + 1e-9)) + 1
    return np.round(spec["min"] + spec["step"] * np.arange(n), ROUND)


def delta_grid(settings: dict, extra_MHz=()) -> np.ndarray:
    """Sorted unique delta values (MHz): the ``delta_MHz`` range plus ``extra_MHz`` (e.g. the bias points')."""
    values = np.concatenate([axis(settings["delta_MHz"]), np.round(np.asarray(list(extra_MHz), float), ROUND)])
    return np.unique(values)


def tg_grid(settings: dict) -> np.ndarray:
    """Gate times (ns) of the map, ascending."""
    return axis(settings["tg_ns"])


def chunk(values: np.ndarray, index: int, count: int) -> np.ndarray:
    """Chunk ``index`` of ``count``: every count-th value from the index-th (cheap and dear deltas mixed)."""
    if not 0 <= index < count:
        raise ValueError(f"chunk {index} of {count}")
    return np.asarray(values)[index::count]


def meets(max_P2b: float, gate_error: float, thresholds: dict) -> bool:
    """Whether a pulse meets ``thresholds`` ({max_P2b, max_gate_error}); NaN never does."""
    return bool(np.isfinite(max_P2b) and np.isfinite(gate_error) and max_P2b <= thresholds["max_P2b"]
                and gate_error <= thresholds["max_gate_error"])


class _Column:
    """DRAG and landscape calibrations at one (t_g, theta), shared by every delta."""

    def __init__(self, device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, probe: dict,
                 grid_settings: dict):
        from wahwah.control.landscape import drag_seed, envelopes, make_panel, point

        self.args = (tg_ns, theta, pulses, numerics, probe)
        self.ref = make_panel(device, tg_ns, theta, pulses, numerics, probe)
        x, beta = drag_seed(self.ref)
        self.drag = point(self.ref, 0.0, 0.0, x, beta)
        self.drag_env = envelopes(self.ref, [0.0], [0.0])
        self.grid_settings = grid_settings
        self.grid = None

    def panel(self, device: Device) -> Panel:
        from wahwah.control.landscape import make_panel

        return make_panel(device, *self.args)

    def drag_point(self, panel: Panel) -> dict:
        """The DRAG pulse's fields with its max_phi P2b on ``panel``'s Q_b (NaN where the pulse is invalid)."""
        from wahwah.control.landscape import leakage

        out = dict(self.drag)
        if out["valid"]:
            p2b, _ = leakage(panel, self.drag_env, [out["A_theta_MHz"] / MHZ_PER_RAD_NS], [out["beta_ns"]])
            out["max_P2b"] = float(p2b[0])
        return out

    def landscape(self, panel: Panel) -> tuple[np.ndarray, np.ndarray, dict]:
        """(A_m, f_m, grid arrays) with max_P2b for ``panel``'s Q_b; the calibration is done once."""
        from wahwah.control.landscape import envelopes, grid_axes, landscape, leakage

        Am, fm = grid_axes(self.grid_settings)
        if self.grid is None:
            self.grid = landscape(panel, Am, fm)
            am, f = np.meshgrid(Am, fm, indexing="ij")
            ok = self.grid["valid"]
            self.valid_env = envelopes(panel, am[ok], f[ok])
            return Am, fm, self.grid
        grid = {k: v.copy() for k, v in self.grid.items()}
        ok = grid["valid"]
        if ok.any():
            p2b, phase = leakage(panel, self.valid_env, grid["A_theta_MHz"][ok] / MHZ_PER_RAD_NS, grid["beta_ns"][ok])
            grid["max_P2b"][ok], grid["phase_of_max_rad"][ok] = p2b, phase
        return Am, fm, grid


def _record(delta: float, theta: str, tg: float, envelope: str, r: dict, thresholds: dict, source: str) -> dict:
    return {"delta_MHz": float(delta), "theta": theta, "tg_ns": float(tg), "envelope": envelope,
            "max_P2b": float(r["max_P2b"]), "gate_error": float(r["gate_error"]),
            "meets": meets(r["max_P2b"], r["gate_error"], thresholds), "source": source,
            "Am": float(r.get("Am", 0.0)), "fm_MHz": float(r.get("fm_MHz", 0.0)), "beta_ns": float(r["beta_ns"]),
            "A_theta_MHz": float(r["A_theta_MHz"]), "speed_limit_ns": float(speed_limit_ns(delta))}


def wahwah_point(column: _Column, panel: Panel, drag: dict, thresholds: dict, starts: int, max_evals: int,
                 log=None) -> tuple[dict, str]:
    """(best Wah-Wah pulse, its source: grid / optimiser / drag) at one delta and (t_g, theta).

    Best: least max_phi P2b among pulses with gate error <= max_gate_error (if there is
    none, the least P2b of any valid pulse, which then does not meet). The optimiser runs
    only if no grid point (nor DRAG) meets already.
    """
    from wahwah.control.landscape import optimise

    cap = thresholds["max_gate_error"]
    Am, fm, grid = column.landscape(panel)
    am, f = np.meshgrid(Am, fm, indexing="ij")
    candidates = []
    p2b = np.where(grid["valid"], grid["max_P2b"], np.nan)
    for allowed in (grid["gate_error"] <= cap, np.ones(p2b.shape, bool)):
        values = np.where(allowed, p2b, np.nan)
        if np.isfinite(values).any():
            i, j = np.unravel_index(np.nanargmin(values), values.shape)
            candidates.append(({**{k: grid[k][i, j] for k in grid}, "Am": am[i, j], "fm_MHz": f[i, j]}, "grid"))
            break
    candidates.append(({**drag, "Am": 0.0, "fm_MHz": 0.0}, "drag"))

    def key(c):
        r = c[0]
        ok = np.isfinite(r["max_P2b"]) and r["gate_error"] <= cap
        return (not ok, r["max_P2b"] if np.isfinite(r["max_P2b"]) else np.inf)

    best = min(candidates, key=key)
    if not meets(best[0]["max_P2b"], best[0]["gate_error"], thresholds):
        allowed = np.where(grid["gate_error"] <= cap, p2b, np.nan)
        if np.isfinite(allowed).any():
            runs = optimise(panel, Am, fm, grid, starts, max_evals, max_gate_error=cap, log=log)
            candidates += [(r, "optimiser") for r in runs if r["feasible"]]
            best = min(candidates, key=key)
    return best


def first_meeting(at, lo: int, hi: int) -> int:
    """The first k in [lo, hi] with ``at(k)`` by bisection, given ``at(hi)``; assumes ``at`` is monotone in k."""
    while lo < hi:
        mid = (lo + hi) // 2
        if at(mid):
            hi = mid
        else:
            lo = mid + 1
    return hi


def speed_map(device: Device, deltas_MHz, settings: dict, pulses: dict, numerics: dict, probe: dict,
              wahwah: bool = True, log=None, columns: dict | None = None) -> list[dict]:
    """Rows (:data:`ROW_FIELDS`) of the map for ``deltas_MHz`` at every theta of ``settings``.

    ``settings``: the config's ``speed_map`` section (tg_ns, thetas, max_P2b,
    max_gate_error, search, landscape); ``probe``: the ``landscape`` section (phases,
    pulses, buffer, calibration; its max_gate_error only marks grid points invalid).
    DRAG rows at every t_g; Wah-Wah rows (unless ``wahwah`` is false) at the t_g the
    search visited. ``columns``: a dict that keeps the calibrations ({theta: {k: column}}) for
    another call on the same t_g grid (they depend on neither delta nor the thresholds).
    """
    deltas = [float(d) for d in np.atleast_1d(deltas_MHz)]
    tgs = tg_grid(settings)
    thresholds = {"max_P2b": settings["max_P2b"], "max_gate_error": settings["max_gate_error"]}
    grid_settings = settings["landscape"]
    starts, evals = grid_settings["optimiser_starts"], grid_settings["optimiser_max_evals"]
    devices = [detuned(device, d) for d in deltas]
    rows = []
    columns = {} if columns is None else columns
    for theta in settings["thetas"]:
        calibrated: dict[int, _Column] = columns.setdefault(theta, {})
        panels: dict[tuple[int, int], Panel] = {}

        def column(k: int) -> _Column:
            if k not in calibrated:
                calibrated[k] = _Column(device, tgs[k], theta, pulses, numerics, probe, grid_settings)
            return calibrated[k]

        def panel(i: int, k: int) -> Panel:
            if (i, k) not in panels:
                panels[i, k] = column(k).panel(devices[i])
            return panels[i, k]

        drag = {}
        for k, tg in enumerate(tgs):
            for i, d in enumerate(deltas):
                drag[i, k] = column(k).drag_point(panel(i, k))
                rows.append(_record(d, theta, tg, "drag", drag[i, k], thresholds, "drag"))
        for i, d in enumerate(deltas if wahwah else []):
            first_drag = next((k for k in range(len(tgs)) if rows_meet(drag[i, k], thresholds)), None)
            visited = {}

            def at(k: int) -> bool:
                if k not in visited:
                    r, source = wahwah_point(column(k), panel(i, k), drag[i, k], thresholds, starts, evals)
                    visited[k] = _record(d, theta, tgs[k], "wahwah", r, thresholds, source)
                return visited[k]["meets"]

            last = len(tgs) - 1 if first_drag is None else first_drag  # DRAG meets there: so does Wah-Wah
            if settings["search"] == "full":
                for k in range(len(tgs)):
                    at(k)
            elif settings["search"] == "scan":
                for k in range(last + 1):
                    if at(k):
                        break
            elif at(last):  # bisect for the first k that meets on [0, last], assuming "meets" is monotone in t_g
                first_meeting(at, 0, last)
            rows += [visited[k] for k in sorted(visited)]
            if log:
                found = [tgs[k] for k in sorted(visited) if visited[k]["meets"]]
                log(f"theta {theta}, delta {d:+.1f} MHz: DRAG {'-' if first_drag is None else tgs[first_drag]} ns, "
                    f"Wah-Wah {min(found) if found else '-'} ns ({len(visited)} t_g visited)")
    return rows


def evaluate_point(device: Device, delta_MHz: float, tg_ns: float, theta: str, settings: dict, pulses: dict,
                   numerics: dict, probe: dict) -> dict[str, dict]:
    """{envelope: row} of DRAG and the best Wah-Wah pulse at one (delta, t_g, theta): one cell of the map."""
    thresholds = {"max_P2b": settings["max_P2b"], "max_gate_error": settings["max_gate_error"]}
    col = _Column(device, tg_ns, theta, pulses, numerics, probe, settings["landscape"])
    panel = col.panel(detuned(device, delta_MHz))
    drag = col.drag_point(panel)
    r, source = wahwah_point(col, panel, drag, thresholds, settings["landscape"]["optimiser_starts"],
                             settings["landscape"]["optimiser_max_evals"])
    return {"drag": _record(delta_MHz, theta, tg_ns, "drag", drag, thresholds, "drag"),
            "wahwah": _record(delta_MHz, theta, tg_ns, "wahwah", r, thresholds, source)}


def rows_meet(r: dict, thresholds: dict) -> bool:
    return meets(r["max_P2b"], r["gate_error"], thresholds)


def shortest(rows: list[dict]) -> list[dict]:
    """Per (theta, delta, envelope): the shortest t_g that meets (NaN if none), and for DRAG (full
    scan) the shortest t_g from which every longer t_g of the grid meets too (``sustained_tg_ns``)."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault((r["theta"], r["delta_MHz"], r["envelope"]), []).append(r)
    out = []
    for (theta, delta, env), group in sorted(groups.items()):
        group = sorted(group, key=lambda r: r["tg_ns"])
        met = [r for r in group if r["meets"]]
        first = met[0] if met else None
        sustained = np.nan
        if env == "drag":
            for r in reversed(group):
                if not r["meets"]:
                    break
                sustained = r["tg_ns"]
        out.append({"theta": theta, "delta_MHz": delta, "envelope": env,
                    "shortest_tg_ns": first["tg_ns"] if first else np.nan,
                    "max_P2b": first["max_P2b"] if first else np.nan,
                    "gate_error": first["gate_error"] if first else np.nan,
                    "sustained_tg_ns": sustained, "tg_visited": len(group),
                    "speed_limit_ns": float(speed_limit_ns(delta))})
    return out


def table(rows: list[dict]) -> list[dict]:
    """``rows`` with, per (theta, delta, envelope), ``shortest_tg_ns`` (NaN: none meets) and ``is_shortest``."""
    best = {(r["theta"], r["delta_MHz"], r["envelope"]): r["shortest_tg_ns"] for r in shortest(rows)}
    out = []
    for r in rows:
        tg = best[r["theta"], r["delta_MHz"], r["envelope"]]
        out.append({**r, "shortest_tg_ns": tg, "is_shortest": bool(r["tg_ns"] == tg)})
    return sorted(out, key=lambda r: (r["theta"], r["delta_MHz"], r["envelope"], r["tg_ns"]))


# The bound: DRAG, Wah-Wah and optimal control at several thresholds (the beyond stage's `bound`).

BOUND_FIELDS = ("delta_MHz", "theta", "family", "threshold", "tg_min_ns", "max_P2b", "gate_error", "peak_MHz",
                "tg_visited", "speed_limit_ns")
FAMILY_ORDER = ("drag", "wahwah", "optimal")


def check_threshold(value: float, name: str) -> float:
    """``value`` if 0 < value < 1, else ConfigError naming ``name`` (an option or key)."""
    if not 0 < value < 1:
        raise ConfigError(f"{name}: threshold {value:g}; allowed: 0 < threshold < 1")
    return float(value)


def optimal_basis(settings: dict, tg_ns: float, rate_GSps: float) -> dict:
    """The ``optimal`` settings with ``basis`` clipped to the pulse's samples (t_g x rate)."""
    return {**settings, "basis": int(min(settings["basis"], round(tg_ns * rate_GSps)))}


def _optimal_search(device: Device, delta: float, theta: str, tgs: np.ndarray, seeds_at, lo: int, hi: int,
                    thresholds: dict, pulses: dict, numerics: dict, probe: dict, optimal: dict, rate_GSps: float):
    """(index of the shortest t_g at which the optimal pulse meets, or None; visited {k: OptimalPulse}).

    Bisection on [lo, hi] (the Wah-Wah result: its pulse is a start), widened to the end of the grid
    if it fails at hi; each optimisation starts from ``seeds_at(k)`` and the nearest visited optimum
    stretched to t_g (warm start).
    """
    from wahwah.control.landscape import make_panel
    from wahwah.control.optimal import SineSeries, optimise

    visited = {}
    dev = detuned(device, delta)

    def at(k: int) -> bool:
        if k not in visited:
            seeds = seeds_at(k)
            if visited:
                near = visited[min(visited, key=lambda j: abs(j - k))].pulse
                K = optimal_basis(optimal, tgs[k], rate_GSps)["basis"]
                c = np.zeros((2, K))
                n = min(K, near.coefficients.shape[1])
                c[:, :n] = near.coefficients[:, :n]
                seeds = {"warm": (SineSeries(float(tgs[k]), c), 1.0), **seeds}
            panel = make_panel(dev, tgs[k], theta, pulses, numerics, probe)
            visited[k] = optimise(panel, optimal_basis(optimal, tgs[k], rate_GSps), seeds, rate_GSps)
        r = visited[k]
        return meets(r.max_P2b, r.gate_error, thresholds)

    last = len(tgs) - 1
    if not at(hi):
        if hi == last or not at(last):
            return None, visited
        lo, hi = hi + 1, last
    return first_meeting(at, lo, hi), visited


def bound(device: Device, deltas_MHz, settings: dict, pulses: dict, numerics: dict, probe: dict, optimal: dict,
          rate_GSps: float, log=None) -> list[dict]:
    """Rows (:data:`BOUND_FIELDS`): the shortest t_g (NaN: none on the grid) of DRAG, Wah-Wah and the optimal
    pulse at each delta, theta and threshold (P2b and gate error both <= it).

    ``settings``: tg_ns, thetas, thresholds, search and landscape (the speed map's Wah-Wah search);
    ``optimal``: the optimiser's settings (:func:`wahwah.control.optimal.optimise`). DRAG and Wah-Wah
    as :func:`speed_map` (continuous envelope); the optimal pulse as played at ``rate_GSps``, seeded
    from DRAG and the best Wah-Wah pulse at that t_g. A stricter threshold's search starts at the
    looser one's result (whatever meets the stricter meets the looser).
    """
    from wahwah.control.landscape import make_panel
    from wahwah.physics.pulses import sampled_waveform

    deltas = [float(d) for d in np.atleast_1d(deltas_MHz)]
    tgs = tg_grid(settings)
    out, floor, columns = [], {}, {}
    for threshold in sorted(settings["thresholds"], reverse=True):
        thresholds = {"max_P2b": threshold, "max_gate_error": threshold}
        rows = speed_map(device, deltas, {**settings, **thresholds}, pulses, numerics, probe, log=log, columns=columns)
        for theta in settings["thetas"]:
            for d in deltas:
                mine = {env: sorted((r for r in rows if r["theta"] == theta and r["delta_MHz"] == d
                                     and r["envelope"] == env), key=lambda r: r["tg_ns"]) for env in ("drag", "wahwah")}
                drag_at = {r["tg_ns"]: r for r in mine["drag"]}
                wah_at = {r["tg_ns"]: r for r in mine["wahwah"]}

                def seeds_at(k):
                    panel = make_panel(device, tgs[k], theta, pulses, numerics, probe)
                    pulses_at = {"DRAG": drag_at[tgs[k]], "Wah-Wah": wah_at.get(tgs[k])}
                    return {name: (panel.shape(r["Am"], r["fm_MHz"], r["beta_ns"]), r["A_theta_MHz"] / MHZ_PER_RAD_NS)
                            for name, r in pulses_at.items()
                            if r is not None and np.isfinite([r["A_theta_MHz"], r["beta_ns"]]).all()
                            and not (name == "Wah-Wah" and r["source"] == "drag")}

                found = {}
                for env in ("drag", "wahwah"):
                    met = [r for r in mine[env] if r["meets"]]
                    r = met[0] if met else None
                    peak = np.nan
                    if r is not None:
                        panel = make_panel(device, r["tg_ns"], theta, pulses, numerics, probe)
                        wave = sampled_waveform(panel.shape(r["Am"], r["fm_MHz"], r["beta_ns"]),
                                                r["A_theta_MHz"] / MHZ_PER_RAD_NS, rate_GSps)
                        peak = float(np.max(np.hypot(wave["I_MHz"], wave["Q_MHz"])))
                    found[env] = (r["tg_ns"] if r else np.nan, r["max_P2b"] if r else np.nan,
                                  r["gate_error"] if r else np.nan, peak, len(mine[env]))
                wah = found["wahwah"][0]
                hi = int(np.searchsorted(tgs, wah)) if np.isfinite(wah) else len(tgs) - 1
                lo = min(floor.get((theta, d), 0), hi)
                k, visited = _optimal_search(device, d, theta, tgs, seeds_at, lo, hi, thresholds, pulses, numerics,
                                             probe, optimal, rate_GSps)
                floor[theta, d] = len(tgs) - 1 if k is None else k
                best = visited[k] if k is not None else None
                found["optimal"] = (float(tgs[k]) if best else np.nan, best.max_P2b if best else np.nan,
                                    best.gate_error if best else np.nan, best.peak_MHz if best else np.nan,
                                    len(visited))
                for env in FAMILY_ORDER:
                    out.append(dict(zip(BOUND_FIELDS, (d, theta, env, threshold, *found[env],
                                                       float(speed_limit_ns(d))))))
                if log:
                    log(f"threshold {threshold:g}, theta {theta}, delta {d:+.1f} MHz: shortest t_g "
                        + ", ".join(f"{env} {found[env][0]:g} ns" for env in FAMILY_ORDER)
                        + f" (optimal: {len(visited)} t_g optimised)")
    return sorted(out, key=lambda r: (r["theta"], r["delta_MHz"], -r["threshold"], FAMILY_ORDER.index(r["family"])))


def bound_settings(run: dict) -> tuple[dict, dict]:
    """(settings of :func:`bound`, its optimiser settings) of a validated run config: ``beyond.bound``'s grids,
    thresholds, thetas and chunks with ``speed_map``'s bias point, search and landscape; ``optimal`` with
    ``beyond.bound``'s max_iterations and random_starts."""
    b, sm = run["beyond"]["bound"], run["speed_map"]
    settings = {**{k: sm[k] for k in ("bias_point", "bias_point_deltas", "search", "landscape")},
                **{k: b[k] for k in ("thresholds", "delta_MHz", "tg_ns", "thetas", "chunks")}}
    return settings, {**run["optimal"], "max_iterations": b["max_iterations"], "random_starts": b["random_starts"]}


def check_bound(settings: dict, rate_GSps: float, n_deltas: int, where=lambda parts: "<config>") -> None:
    """Cross-checks of :func:`bound_settings`' settings the schema cannot make (ConfigError naming the key)."""
    def fail(parts, message):
        raise ConfigError(f"{where(parts)}: key '{key_path(parts)}': {message}")

    for name in ("delta_MHz", "tg_ns"):
        if settings[name]["max"] < settings[name]["min"]:
            fail(["beyond", "bound", name, "max"], f"must not be below {name}.min = {settings[name]['min']}")
    samples = tg_grid(settings) * rate_GSps
    if np.any(np.abs(samples - np.round(samples)) > 1e-9):
        fail(["beyond", "bound", "tg_ns"], f"every t_g must be a whole number of samples at pulses.sample_rate_GSps "
             f"= {rate_GSps:g}; allowed: min and step multiples of {1 / rate_GSps:g} ns")
    if settings["chunks"] > n_deltas:
        fail(["beyond", "bound", "chunks"], f"{settings['chunks']} chunks for {n_deltas} delta values; allowed: at "
             "most one chunk per delta")
