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

Settings, grids and checks: :mod:`wahwah.control.speed_settings`; the bound (with optimal
control): :mod:`wahwah.control.bound`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from wahwah.control.landscape import (Panel, drag_seed, envelopes, grid_axes, landscape, leakage, make_panel,
                                      point)
from wahwah.control.optimiser import optimise
from wahwah.control.speed_settings import tg_grid
from wahwah.physics.device import Device
from wahwah.physics.pulses import MHZ_PER_RAD_NS

ROW_FIELDS = ("delta_MHz", "theta", "tg_ns", "envelope", "max_P2b", "gate_error", "meets", "source", "Am",
              "fm_MHz", "beta_ns", "A_theta_MHz", "speed_limit_ns")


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


def meets(max_P2b: float, gate_error: float, thresholds: dict) -> bool:
    """Whether a pulse meets ``thresholds`` ({max_P2b, max_gate_error}); NaN never does."""
    return bool(np.isfinite(max_P2b) and np.isfinite(gate_error) and max_P2b <= thresholds["max_P2b"]
                and gate_error <= thresholds["max_gate_error"])


class _Column:
    """DRAG and landscape calibrations at one (t_g, theta), shared by every delta."""

    def __init__(self, device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, probe: dict,
                 grid_settings: dict):
        self.args = (tg_ns, theta, pulses, numerics, probe)
        self.ref = make_panel(device, tg_ns, theta, pulses, numerics, probe)
        x, beta = drag_seed(self.ref)
        self.drag = point(self.ref, 0.0, 0.0, x, beta)
        self.drag_env = envelopes(self.ref, [0.0], [0.0])
        self.grid_settings = grid_settings
        self.grid = None

    def panel(self, device: Device) -> Panel:
        return make_panel(device, *self.args)

    def drag_point(self, panel: Panel) -> dict:
        """The DRAG pulse's fields with its max_phi P2b on ``panel``'s Q_b (NaN where the pulse is invalid)."""
        out = dict(self.drag)
        if out["valid"]:
            p2b, _ = leakage(panel, self.drag_env, [out["A_theta_MHz"] / MHZ_PER_RAD_NS], [out["beta_ns"]])
            out["max_P2b"] = float(p2b[0])
        return out

    def landscape(self, panel: Panel) -> tuple[np.ndarray, np.ndarray, dict]:
        """(A_m, f_m, grid arrays) with max_P2b for ``panel``'s Q_b; the calibration is done once."""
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
