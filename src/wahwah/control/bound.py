"""The bound: the shortest t_g of DRAG, Wah-Wah and optimal control at each delta and threshold (the beyond
stage's ``bound`` rules, ``wahwah speed-limit``).

DRAG and Wah-Wah as the speed-limit map (:func:`wahwah.control.speed_map.speed_map`, continuous
envelopes); the optimal pulse (:func:`wahwah.control.optimal.optimise`) as played at the clock,
bisected below Wah-Wah's shortest t_g and warm-started from the nearest optimum. Units: MHz for
delta (f = omega / 2pi), ns for t_g. Settings: :func:`wahwah.control.speed_settings.bound_settings`.
"""

from __future__ import annotations

import numpy as np

from wahwah.control.landscape import make_panel
from wahwah.control.optimal import SineSeries, optimise
from wahwah.control.speed_map import detuned, first_meeting, meets, speed_limit_ns, speed_map
from wahwah.control.speed_settings import optimal_basis, tg_grid
from wahwah.physics.device import Device
from wahwah.physics.pulses import MHZ_PER_RAD_NS, sampled_waveform

BOUND_FIELDS = ("delta_MHz", "theta", "family", "threshold", "tg_min_ns", "max_P2b", "gate_error", "peak_MHz",
                "tg_visited", "speed_limit_ns")
FAMILY_ORDER = ("drag", "wahwah", "optimal")


def _optimal_search(device: Device, delta: float, theta: str, tgs: np.ndarray, seeds_at, lo: int, hi: int,
                    thresholds: dict, pulses: dict, numerics: dict, probe: dict, optimal: dict, rate_GSps: float):
    """(index of the shortest t_g at which the optimal pulse meets, or None; visited {k: OptimalPulse}).

    Bisection on [lo, hi] (the Wah-Wah result: its pulse is a start), widened to the end of the grid
    if it fails at hi; each optimisation starts from ``seeds_at(k)`` and the nearest visited optimum
    stretched to t_g (warm start).
    """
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
    as :func:`wahwah.control.speed_map.speed_map` (continuous envelope); the optimal pulse as played at
    ``rate_GSps``, seeded from DRAG and the best Wah-Wah pulse at that t_g. A stricter threshold's search starts at the
    looser one's result (whatever meets the stricter meets the looser).
    """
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
