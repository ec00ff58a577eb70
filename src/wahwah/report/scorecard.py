"""Scorecard rows of every stage: device numbers, Figs. 2/S2, Table S3 betas, landscapes, decoherence.

Each row: quantity, paper_value, simulated_value, unit, source (the contract columns).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.io import scorecard_rows


def row(quantity: str, paper, simulated, unit: str, source: str) -> dict:
    return {"quantity": quantity, "paper_value": paper, "simulated_value": simulated,
            "unit": unit, "source": source}


def device_rows(summaries: list[dict]) -> list[dict]:
    """delta per bias point, the Q_a leakage - Q_b qubit detuning, speed-limit numbers."""
    paper_delta = {1: 57.0, 2: -60.0, 3: -81.0}
    rows = []
    for s in summaries:
        b = s["bias_point"]
        if b in paper_delta:
            rows.append(row(f"delta/2pi at bias point {b}", paper_delta[b], s["delta_MHz"], "MHz",
                            "main text; Table S1"))
        if b == 1:
            qa, qb = s["transmons"]["qa"], s["transmons"]["qb"]
            rows.append(row("(omega12a - omega01b)/2pi at bias point 1", -770.0,
                            (qa["f12_GHz"] - qb["f01_GHz"]) * 1e3, "MHz", "main text"))
            rows.append(row("speed limit 2pi/|delta| at bias point 1", 20.0, 1e3 / abs(s["delta_MHz"]),
                            "ns", "main text"))
            for tg, paper in ((20.0, 1.1), (24.0, 1.4)):
                rows.append(row(f"tg*|delta|/2pi at tg = {tg:g} ns", paper, tg * abs(s["delta_MHz"]) * 1e-3,
                                "1", "Fig. S4 caption"))
    return rows


def _final(strobe: pd.DataFrame, envelope: str, qubit: str, level: int) -> float:
    sel = strobe[(strobe.envelope == envelope) & (strobe.qubit == qubit) & (strobe.level == level)]
    return float(sel.loc[sel.t_ns.idxmax(), "population"])


def strobe_rows(strobe: pd.DataFrame, figure: str, theta: str) -> list[dict]:
    """Leakage claims of Figs. 2 and S2 (final populations after the pulse train)."""
    initial_p1b = float(strobe[(strobe.qubit == "qb") & (strobe.level == 1) & (strobe.t_ns == 0)
                               & (strobe.envelope == "drag")].population.iloc[0])
    rows = []
    if theta == "pi":
        rows.append(row("fraction of initial P1b leaked to |2b> by 4 Q_a DRAG pi pulses", 0.5,
                        _final(strobe, "drag", "qb", 2) / initial_p1b, "1", f"main text, {figure}"))
    else:
        rows.append(row(f"final P2b after 4 Q_a DRAG {theta} pulses (large)", np.nan,
                        _final(strobe, "drag", "qb", 2), "1", figure))
    rows.append(row(f"final P2b after 4 Q_a Wah-Wah {theta} pulses", 0.0, _final(strobe, "wahwah", "qb", 2),
                    "1", figure))
    for env in ("drag", "wahwah"):
        rows.append(row(f"final P2a (internal leakage) after 4 Q_a {env} {theta} pulses", 0.0,
                        _final(strobe, env, "qa", 2), "1", figure))
    return rows


def gate_rows(gates: pd.DataFrame) -> list[dict]:
    """Table S3 betas against calibrated ones, the area estimate's accuracy, A_pi/2 = A_pi / 2."""
    rows = []
    paper = gates[gates.parameters == "paper"]
    cal = gates[gates.parameters == "calibrated"].set_index(["bias_point", "tg_ns", "target", "envelope", "theta"])
    for _, r in paper.iterrows():
        key = (r.bias_point, r.tg_ns, r.target, r.envelope, r.theta)
        if key in cal.index:
            rows.append(row(f"beta of {r.target} {r.envelope} {r.theta}, tg = {r.tg_ns:g} ns, bias point "
                            f"{r.bias_point}", r.beta_paper_ns, cal.loc[key, "beta_ns"], "ns", "Table S3"))
    ww = paper[(paper.envelope == "wahwah") & (paper.bias_point == 1)]  # tuned there by hand
    if len(ww):
        rows.append(row("accuracy of the area-preserving A_theta estimate "
                        "(max |A/A_est - 1|, Wah-Wah, bias point 1)",
                        0.004, float(ww.area_estimate_error.abs().max()), "1", "Supplement, Pulse tuning"))
    drag = paper[(paper.envelope == "drag")].set_index(["bias_point", "tg_ns", "target", "theta"])
    ratios = [drag.loc[(b, t, q, "pi/2"), "A_theta_MHz"] / drag.loc[(b, t, q, "pi"), "A_theta_MHz"]
              for (b, t, q, th) in drag.index if th == "pi" and (b, t, q, "pi/2") in drag.index]
    if ratios:
        rows.append(row("A_pi/2 / A_pi of DRAG pulses (mean over gates)", 0.5, float(np.mean(ratios)), "1",
                        "Supplement, Pulse tuning"))
    return rows


def foundation_scorecard(summaries: list[dict], gates: pd.DataFrame, strobes: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """All foundation rows; ``strobes`` maps theta ('pi', 'pi/2') to its traces."""
    figures = {"pi": "Fig. 2", "pi/2": "Fig. S2"}
    rows = device_rows(summaries) + gate_rows(gates)
    for theta, frame in strobes.items():
        rows += strobe_rows(frame, figures[theta], theta)
    return scorecard_rows(rows)


def landscape_rows(optima: pd.DataFrame) -> pd.DataFrame:
    """Table S3's Wah-Wah parameters against the simulated optimum and the valley bottom nearest them.

    Per (bias point, t_g, theta) with a Table S3 entry: A_m, f_m and beta of the global
    optimum and of the local one reached from Table S3's point, and max_phi P2b at Table
    S3's parameters, at the optimum and with DRAG (the paper quotes no P2b: NaN).
    """
    rows = []
    for _, r in optima.dropna(subset=["Am_paper"]).iterrows():
        where = f"Q_a W-W {r.theta}, tg = {r.tg_ns:g} ns, bias point {r.bias_point}"
        for what, col, unit in (("A_m", "Am", "1"), ("f_m", "fm_MHz", "MHz"), ("beta", "beta_ns", "ns")):
            rows.append(row(f"{what} of the simulated optimum, {where}", r[f"{col}_paper"], r[f"{col}_opt"], unit,
                            "Table S3; Fig. S3"))
            rows.append(row(f"{what} of the simulated valley bottom nearest Table S3, {where}", r[f"{col}_paper"],
                            r[f"{col}_local"], unit, "Table S3; Fig. S3"))
        for label, col in (("Table S3's parameters", "max_P2b_paper"), ("the simulated optimum", "max_P2b_opt"),
                           ("DRAG", "max_P2b_drag")):
            rows.append(row(f"max_phi P2b after four pulses at {label}, {where}", np.nan, r[col], "1",
                            "Fig. S3; Supplement, Simulation"))
    return scorecard_rows(rows) if rows else pd.DataFrame(columns=["quantity", "paper_value", "simulated_value",
                                                                    "unit", "source"])


# Decoherence stage: Table S2 T2s and the virtual-Z phases.
NAMES = {"qa": "Qa", "qb": "Qb"}
PULSES = {("qb", "qa", "wahwah"): "Qb phase per Qa Wah-Wah", ("qa", "qb", "drag"): "Qa phase per Qb DRAG"}


def decoherence_scorecard(t2: pd.DataFrame, vz: pd.DataFrame, coupling: dict) -> pd.DataFrame:
    """T2 Ramsey/echo of each transmon; |phase| per pulse (paper quotes magnitudes)."""
    rows = []
    for _, r in t2.iterrows():
        for exp, label in (("ramsey", "Ramsey"), ("echo", "echo")):
            rows.append(row(f"T2 {label} {NAMES[r.transmon]}", r[f"T2_{exp}_table_us"], r[f"T2_{exp}_us"],
                            "us", "Table S2"))
    for _, r in vz.iterrows():
        name = PULSES.get((r.spectator, r.driven, r.envelope))
        if name is None or np.isnan(r.paper_deg_per_pulse):
            continue
        suffix = "" if r.parameters == "paper" else f" ({r.parameters} parameters)"
        rows.append(row(f"{name} {r.theta} pulse{suffix}", r.paper_deg_per_pulse, abs(r.phase_deg_per_pulse),
                        "deg", "main text, virtual z calibration"))
    rows.append(row("omega01b-drive coupling lambda1 to Qa reproducing 9.3 deg per pi (fitted)", np.nan,
                    coupling["fitted"], "1", "main text (fit); Table S-couplings gives no value"))
    return scorecard_rows(rows)
