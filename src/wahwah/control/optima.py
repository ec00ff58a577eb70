"""Simulated Wah-Wah optima of one landscape panel beside Table S3 (results/tables/wahwah_optima.csv).

Three pulses per (bias point, t_g, theta): DRAG (the landscape's A_m = 0 column: A_theta
and beta calibrated), Table S3's Wah-Wah (its A_m, f_m and beta, A_theta calibrated:
``paper``; and with beta calibrated too: ``paper_cal``), and the simulated optimum
(least max_phi P2b over the grid valleys refined by Nelder-Mead). Where Table S3 has the
pulse, the optimiser only accepts gate errors no larger than that of Table S3's pulse
(so the optimum is at least as good on both counts). ``local`` is the optimum reached
from Table S3's point under the landscape's own gate-error threshold only, i.e. the
bottom of the map's valley in which the paper's manual optimum lies. :func:`robust_optimum` is the
Wah-Wah pulse of least worst case over delta errors (``wahwah design --robust-MHz``).
"""

from __future__ import annotations

import numpy as np

from wahwah.control.gates import CalibrationError, calibrate
from wahwah.control.landscape import Panel, envelopes, leakage
from wahwah.control.optimiser import Points, optimise, optimise_many
from wahwah.physics.pulses import MHZ_PER_RAD_NS

NAN = float("nan")


def paper_point(panel: Panel, Am: float, fm_MHz: float, beta_ns: float) -> dict:
    """Table S3's pulse: beta fixed, A_theta calibrated by :func:`wahwah.gates.calibrate`.

    P2b is reported even above the landscape's gate-error threshold; ``valid`` says whether it is below.
    """
    try:
        gate = calibrate(panel.op_a, panel.shape(Am, fm_MHz, beta_ns), panel.theta, panel.lambda1, panel.dt_ns,
                         fix_beta=True, tol=panel.tol)
    except CalibrationError:
        return {"max_P2b": NAN, "gate_error": NAN, "A_theta_MHz": NAN, "valid": False}
    p2b, _ = leakage(panel, envelopes(panel, [Am], [fm_MHz]), [gate.amplitude], [beta_ns])
    return {"max_P2b": float(p2b[0]), "gate_error": gate.gate_error, "A_theta_MHz": gate.amplitude * MHZ_PER_RAD_NS,
            "valid": gate.gate_error <= panel.max_gate_error}


def optimum_row(panel: Panel, keys: dict, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, paper: dict | None,
                starts: int, max_evals: int, log=None) -> dict:
    """One row of the optima table; ``paper`` is the Table S3 row (Am, fm_MHz, beta_ns) or None."""
    zero = int(np.argmin(np.abs(Am)))
    row = dict(keys)
    row.update({"max_P2b_drag": grid["max_P2b"][zero, 0], "gate_error_drag": grid["gate_error"][zero, 0],
                "beta_ns_drag": grid["beta_ns"][zero, 0]})
    extra = [(paper["Am"], paper["fm_MHz"])] if paper else []
    fixed = paper_point(panel, paper["Am"], paper["fm_MHz"], paper["beta_ns"]) if paper else None
    cap = min(panel.max_gate_error, fixed["gate_error"]) if fixed and np.isfinite(fixed["gate_error"]) else None
    # the optimum's search and (with Table S3's pulse) the local one from Table S3's point, in lockstep, sharing
    # every calibrated point
    points = Points(panel, Am, fm_MHz, grid)
    searches = [{"starts": starts, "extra_starts": extra, "max_gate_error": cap}]
    if paper:
        searches.append({"starts": 0, "extra_starts": extra, "max_gate_error": None})
    found = optimise_many(panel, Am, fm_MHz, grid, searches, max_evals, log=log, points=points)
    runs = found[0]
    best = min(runs, key=lambda r: r["max_P2b"] if r["feasible"] else np.inf)
    row.update({"Am_opt": best["Am"], "fm_MHz_opt": best["fm_MHz"], "beta_ns_opt": best["beta_ns"],
                "A_theta_MHz_opt": best["A_theta_MHz"], "max_P2b_opt": best["max_P2b"],
                "gate_error_opt": best["gate_error"], "internal_leakage_opt": best["internal_leakage"],
                "gate_error_cap": panel.max_gate_error if cap is None else cap})
    cols = ("Am_paper", "fm_MHz_paper", "beta_ns_paper", "A_theta_MHz_paper", "max_P2b_paper", "gate_error_paper",
            "valid_paper", "beta_ns_paper_cal", "max_P2b_paper_cal", "gate_error_paper_cal", "Am_local",
            "fm_MHz_local", "beta_ns_local", "max_P2b_local", "gate_error_local")
    row.update(dict.fromkeys(cols, NAN))
    if paper:
        cal = found[1][0]
        start = points.records([(paper["Am"], paper["fm_MHz"])])[0]
        row.update({"Am_paper": paper["Am"], "fm_MHz_paper": paper["fm_MHz"], "beta_ns_paper": paper["beta_ns"],
                    "A_theta_MHz_paper": fixed["A_theta_MHz"], "max_P2b_paper": fixed["max_P2b"],
                    "gate_error_paper": fixed["gate_error"], "valid_paper": fixed["valid"],
                    "beta_ns_paper_cal": start["beta_ns"], "max_P2b_paper_cal": start["max_P2b"],
                    "gate_error_paper_cal": start["gate_error"],
                    "Am_local": cal["Am"], "fm_MHz_local": cal["fm_MHz"], "beta_ns_local": cal["beta_ns"],
                    "max_P2b_local": cal["max_P2b"], "gate_error_local": cal["gate_error"]})
    return row


def robust_optimum(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, row: dict, starts: int,
                   max_evals: int, offsets_MHz, log=None) -> dict:
    """The Wah-Wah pulse of least worst case max_phi P2b over the delta offsets ``offsets_MHz`` (MHz).

    :func:`wahwah.control.optimiser.optimise` with the offsets, from the ``starts`` deepest valleys of the
    worst-case map and from the nominal optimum of ``row`` (an :func:`optimum_row`; so its worst case is at
    most the nominal optimum's), under the row's gate-error cap. A :func:`point` dict with ``worst_P2b``.
    """
    nominal = [(row["Am_opt"], row["fm_MHz_opt"])] if np.isfinite(row["Am_opt"]) else []
    runs = optimise(panel, Am, fm_MHz, grid, starts, max_evals, extra_starts=nominal,
                    max_gate_error=row["gate_error_cap"], offsets_MHz=offsets_MHz, log=log)
    return min(runs, key=lambda r: r["worst_P2b"] if r["feasible"] else np.inf)
