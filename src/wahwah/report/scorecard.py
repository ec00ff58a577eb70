"""Scorecard rows of every stage: device numbers, Figs. 2/S2, Table S3 betas, landscapes, decoherence.

Each row: quantity, paper_value, simulated_value, unit, source (the contract columns).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.rb import select_case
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
    rows.append(row("omega01b-drive coupling lambda1 to Qa used by the virtual-Z, RB and QPT stages", np.nan,
                    coupling["used"], "1", f"decoherence.virtual_z.qb_drive_coupling_to_qa: {coupling.get('choice', '')}"
                    " (fitted: the inference stage's posterior mean)"))
    return scorecard_rows(rows)


# RB stage (Figs. 3 and S4). EPS from the selected (amplitude-free) fit unless a row names
# the paper's model; "shortest" t_s: t_b = 2 ns standard, t_b = t_g + 4 ns alternating.
def _at_shortest(sel: pd.DataFrame, model: str | None = None) -> pd.Series:
    sel = sel[np.isclose(sel.ts_ns, sel.ts_ns.min())]
    return (sel[sel.selected] if model is None else sel[sel.model == model]).iloc[0]


def rb_scorecard(eps: pd.DataFrame, extrapolation: pd.DataFrame, main_tg: float, pauli_set: str,
                 noise_fit: dict | None = None) -> pd.DataFrame:
    """The RB numbers the paper quotes (Fig. 3, its caption, the supplement, the abstract) and Fig. S4's.

    With ``noise_fit`` (Q_b's correlation time fitted to its minimal standard-RB EPS) that row is
    marked ``consumed_by_fit``: it is an input of the model, not a prediction.
    """
    rows = []
    if noise_fit is not None:
        rows.append(row("Qb low-frequency noise correlation time tau_c (fitted)", np.nan, noise_fit["qb"], "us",
                        f"fit to the {noise_fit['measurement']} = {noise_fit['target_eps']:g}"))
    base = eps[eps.pauli_set == pauli_set]
    src3 = "Fig. 3 and main text"
    for tg in sorted(base.tg_ns.unique()):
        at = base[np.isclose(base.tg_ns, tg)]
        main = np.isclose(tg, main_tg)
        tag = f"tg = {tg:g} ns"
        src = src3 if main else "Fig. S4"
        for target, env, params, name in (("qb", "drag", None, "Qb DRAG"), ("qa", "drag", None, "Qa DRAG"),
                                          ("qa", "wahwah", "paper", "Qa Wah-Wah (Table S3)"),
                                          ("qa", "wahwah", "optimised", "Qa Wah-Wah (optimised)")):
            sel = select_case(at, target, "standard", env, "none", params)
            sel = sel[sel.selected]
            best = sel.loc[sel.eps.idxmin()]
            rows.append(row(f"minimal standard-RB EPS, {name}, {tag} (t_s = {best.ts_ns:g} ns)",
                            0.004 if main and env == "drag" else np.nan, best.eps, "1", src))
            if noise_fit is not None and main and target == "qb":
                rows[-1]["consumed_by_fit"] = "decoherence.correlation_time_us.qb"
        for target, name, paper in (("qb", "Qb", (-6e-4, 9e-4)), ("qa", "Qa", (-7e-4, 9e-4))):
            ex = extrapolation[(extrapolation.target == target) & (extrapolation["mode"] == "standard")
                               & (extrapolation.target_envelope == "drag") & np.isclose(extrapolation.tg_ns, tg)
                               & (extrapolation.pauli_set == pauli_set)].iloc[0]
            rows.append(row(f"standard-RB EPS(t_s) intercept at t_s = 0, {name} DRAG, {tag}",
                            paper[0] if main else np.nan, ex.intercept, "1", "Fig. 3 caption" if main else "Fig. S4"))
            rows.append(row(f"... its 95 % half-width, {name} DRAG, {tag}", paper[1] if main else np.nan,
                            (ex.intercept_ci_high - ex.intercept_ci_low) / 2, "1", "Fig. 3 caption" if main else "Fig. S4"))
        drag = select_case(at, "qb", "alternating", "drag", "drag")
        rows.append(row(f"alternating-RB EPS of Qb with Qa DRAG, {tag} (shortest t_s = {drag.ts_ns.min():g} ns)",
                        0.05 if main else np.nan, _at_shortest(drag).eps, "1", src))
        rows.append(row(f"... leakage-model EPS (paper's estimator), {tag}", 0.05 if main else np.nan,
                        _at_shortest(drag, "leakage").eps, "1", "supplement, RB"))
        rows.append(row(f"... leakage-model asymptote A, {tag}", 0.33 if main else np.nan,
                        _at_shortest(drag, "leakage").A, "1", "supplement, RB (at 't_s = 36 ns', see docs/modelling/rb.md)"))
        for params in ("paper", "optimised"):
            ww = select_case(at, "qb", "alternating", "drag", "wahwah", other_parameters=params)
            qa = select_case(at, "qa", "alternating", "wahwah", "drag", target_parameters=params)
            if ww.empty:
                continue
            label = "Table S3" if params == "paper" else "optimised"
            for who, sel in (("Qb with Qa Wah-Wah", ww), ("Qa Wah-Wah with Qb DRAG", qa)):
                rows.append(row(f"alternating-RB EPS of {who} ({label}), {tag}", 0.009 if main else np.nan,
                                _at_shortest(sel).eps, "1", "abstract: 0.8-1.0 %" if main else "Fig. S4"))
            rows.append(row(f"standard-model asymptote A, Qb alternating with Qa Wah-Wah ({label}), {tag}",
                            0.5 if main else np.nan, _at_shortest(ww, "standard").A, "1", "supplement, RB (0.50 +- 0.05)"))
        qb = select_case(at, "qb", "standard", "drag", "none")
        rows.append(row(f"standard-model asymptote A, Qb standard RB, {tag}", 0.5 if main else np.nan,
                        _at_shortest(qb, "standard").A, "1", "supplement, RB (0.50 +- 0.05)"))
    return scorecard_rows(rows)


# Tomography stage (Figs. 4 and S5), from the paper's estimator (least squares through the readout).
def qpt_scorecard(table: pd.DataFrame) -> pd.DataFrame:
    """True idling against the model, Wah-Wah's distance from true idling, DRAG's shortfall and its F1/F2 split."""
    rows = []
    lsq = table[table.estimator == "lsq"]
    for tg in sorted(lsq.tg_ns.unique()):
        at = lsq[np.isclose(lsq.tg_ns, tg)]
        true = at[at.scenario == "true_idle"].set_index("t_idle_ns").sort_index()
        src = "Fig. 4" if np.isclose(tg, 16) else "Fig. 4 (c, d)"
        for t_us in (1.0, 2.0):
            if np.isclose(true.index, 1e3 * t_us).any():
                r = true.loc[true.index[np.isclose(true.index, 1e3 * t_us)][0]]
                rows.append(row(f"true-idling F_gate at t_i = {t_us:g} us, tg = {tg:g} ns (model: T1, simulated T_phi)",
                                r.F_gate_model, r.F_gate, "1", f"{src}, supplement model"))
        for (scenario, params), grp in at[at.scenario != "true_idle"].groupby(["scenario", "parameters"]):
            g = grp.set_index("t_idle_ns").sort_index()
            diff = g.F_gate - true.F_gate.reindex(g.index)
            if scenario == "wahwah_rb":
                rows.append(row(f"max |F_gate(Qa Wah-Wah RB, {params}) - F_gate(true idle)|, tg = {tg:g} ns", 0.0,
                                float(diff.abs().max()), "1", f"{src}: indistinguishable"))
                continue
            worst = diff.idxmin()
            rows.append(row(f"largest F_gate shortfall under Qa DRAG RB, tg = {tg:g} ns (t_i = {worst / 1e3:g} us)",
                            np.nan, float(-diff.min()), "1", f"{src}: worse at shorter tg"))
            for q, what in (("F1", "population transfer"), ("F2", "coherence")):
                rows.append(row(f"... its {q} shortfall ({what}), tg = {tg:g} ns", np.nan,
                                float(true.loc[worst, q] - g.loc[worst, q]), "1", "Fig. S5: leakage, not phase"))
            rows.append(row(f"... leaked population P_leak there, tg = {tg:g} ns", np.nan, float(g.loc[worst, "P_leak"]),
                            "1", "Fig. S5"))
    return scorecard_rows(rows)


# The inference stage's predictions (results/tables/predictions.csv) beside the scorecard rows they
# correspond to: prediction name -> the start of the scorecard quantity at the predictive t_g.
def calibrated_quantities(tg_ns: float) -> dict[str, str]:
    tag = f"tg = {tg_ns:g} ns"
    return {
        "fig2_drag_pi_leaked_fraction": "fraction of initial P1b leaked to |2b> by 4 Q_a DRAG pi pulses",
        "fig2_wahwah_pi_P2b": "final P2b after 4 Q_a Wah-Wah pi pulses",
        "fig2_drag_pi_P2a": "final P2a (internal leakage) after 4 Q_a drag pi pulses",
        "fig2_wahwah_pi_P2a": "final P2a (internal leakage) after 4 Q_a wahwah pi pulses",
        "figS2_wahwah_pi2_P2b": "final P2b after 4 Q_a Wah-Wah pi/2 pulses",
        "phase_qb_wahwah_pi_deg": "Qb phase per Qa Wah-Wah pi pulse",
        "phase_qb_wahwah_pi2_deg": "Qb phase per Qa Wah-Wah pi/2 pulse",
        "phase_qa_drag_pi_deg": "Qa phase per Qb DRAG pi pulse",
        "phase_qa_drag_pi2_deg": "Qa phase per Qb DRAG pi/2 pulse",
        "beta_qa_drag_tg16_ns": "beta of qa drag pi, tg = 16 ns, bias point 1",
        "beta_qb_drag_tg16_ns": "beta of qb drag pi, tg = 16 ns, bias point 1",
        "rb_qb_baseline_eps": f"minimal standard-RB EPS, Qb DRAG, {tag}",
        "rb_qa_baseline_eps": f"minimal standard-RB EPS, Qa DRAG, {tag}",
        "rb_qb_intercept": f"standard-RB EPS(t_s) intercept at t_s = 0, Qb DRAG, {tag}",
        "rb_qa_intercept": f"standard-RB EPS(t_s) intercept at t_s = 0, Qa DRAG, {tag}",
        "rb_qb_alt_drag_eps": f"alternating-RB EPS of Qb with Qa DRAG, {tag}",
        "rb_qb_alt_drag_eps_leakage": f"... leakage-model EPS (paper's estimator), {tag}",
        "rb_qb_alt_drag_A": f"... leakage-model asymptote A, {tag}",
        "rb_qb_alt_wahwah_eps": f"alternating-RB EPS of Qb with Qa Wah-Wah (Table S3), {tag}",
        "rb_qa_alt_wahwah_eps": f"alternating-RB EPS of Qa Wah-Wah with Qb DRAG (Table S3), {tag}",
        "rb_qb_alt_wahwah_A": f"standard-model asymptote A, Qb alternating with Qa Wah-Wah (Table S3), {tag}",
        "rb_qb_standard_A": f"standard-model asymptote A, Qb standard RB, {tag}",
        "qpt_wahwah_max_diff": f"max |F_gate(Qa Wah-Wah RB, paper) - F_gate(true idle)|, {tag}",
        "qpt_drag_shortfall": f"largest F_gate shortfall under Qa DRAG RB, {tag}",
    }


def with_calibrated(scorecard: pd.DataFrame, predictions: pd.DataFrame, tg_ns: float) -> pd.DataFrame:
    """The scorecard with ``calibrated_value`` (the calibrated model, where the inference stage evaluated it)
    and ``calibrated_consumed_by_fit`` (what the calibrated model consumed: the train rows, and the
    rows consumed for both models)."""
    out = scorecard.copy()
    out["calibrated_value"] = np.nan
    out["calibrated_consumed_by_fit"] = ""
    pred = predictions.set_index("quantity")
    for name, start in calibrated_quantities(tg_ns).items():
        if name not in pred.index:
            continue
        hit = out.quantity.astype(str).str.startswith(start)
        out.loc[hit, "calibrated_value"] = float(pred.loc[name, "calibrated_value"])
        consumed = "inference (train)" if pred.loc[name, "role"] == "train" else str(pred.loc[name, "consumed_by_fit"])
        out.loc[hit, "calibrated_consumed_by_fit"] = "" if consumed == "nan" else consumed
    return out


# RB rows judged also by the sampling distribution of the paper's estimator (issue 19, §2).
SAMPLING_ROWS = {"minimal standard-RB EPS, Qb DRAG, tg = {tg} ns": "qb_standard",
                 "minimal standard-RB EPS, Qa DRAG, tg = {tg} ns": "qa_standard",
                 "alternating-RB EPS of Qb with Qa DRAG, tg = {tg} ns": "qb_alternating_drag",
                 "... leakage-model EPS (paper's estimator), tg = {tg} ns": "qb_alternating_drag",
                 "alternating-RB EPS of Qb with Qa Wah-Wah (Table S3), tg = {tg} ns": "qb_alternating_wahwah_paper",
                 "alternating-RB EPS of Qb with Qa Wah-Wah (optimised), tg = {tg} ns": "qb_alternating_wahwah_optimised"}


# Rows the model-adequacy study (target `adequacy`: inference_loo.csv, model_comparison.csv) found unexplained:
# quantity prefix -> what the study says (docs/modelling/model_comparison.md has the numbers).
EXPLANATIONS = {
    "alternating-RB EPS of Qb with Qa DRAG, tg = 16 ns": (
        "not reproduced, not explained: the paper's value lies outside the sampling range of its own protocol "
        "repeated (target protocol); no coupling setting (inference_loo) predicts it held out; of the tested "
        "extensions, a low-pass drive line (its bandwidth fitted on the training data, which it fits better) "
        "moves it about halfway towards the paper, not into its interval (model_comparison, line_sensitivity); "
        "the bus exchange J, fitted and simulated on the coupled pair, moves it by less than the spread between "
        "RB sequence subsets (pair_* columns); the counter-rotating terms (beyond_rwa) by less than 0.1 % per "
        "step; see docs/modelling/model_comparison.md"),
    "max |F_gate(Qa Wah-Wah RB, paper) - F_gate(true idle)|, tg = 16 ns": (
        "not explained: the calibrated model and the bus-J extension leave Qb's F_gate under Table S3's Wah-Wah "
        "below true idling (model_comparison); see docs/modelling/model_comparison.md"),
}


def with_explanations(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with an ``explanation`` column: :data:`EXPLANATIONS` where a quantity starts with a key."""
    out = rows.copy()
    out["explanation"] = [next((text for key, text in EXPLANATIONS.items() if q.startswith(key)), "")
                          for q in out.quantity]
    return out


def with_sampling(rows: pd.DataFrame, summary: pd.DataFrame, main_tg: float) -> pd.DataFrame:
    """RB scorecard rows with ``sampling_percentile``: where the paper's value falls in the distribution of the
    paper's estimator over repeats of its protocol (estimator_summary.csv: first Pauli set and shot count, each
    case's shortest t_s; a row quoting another t_s is left out), and ``sampling_verdict``: consistent when
    inside the central 95 %, else inconsistent."""
    out = rows.copy()
    out["sampling_percentile"], out["sampling_verdict"] = np.nan, ""
    own = summary[summary.paper_estimator.astype(bool)]
    if own.empty:
        return out
    own = own[(own.pauli_set == own.pauli_set.iloc[0]) & (own.shots == own.shots.iloc[0])]
    for pattern, case in SAMPLING_ROWS.items():
        prefix = pattern.format(tg=f"{main_tg:g}")
        row = own[own.case == case]
        if row.empty:
            continue
        # a row quoting another t_s (a minimum away from the shortest step) is not the protocol's number
        ts = out.quantity.str.extract(r"t_s = ([\d.]+) ns", expand=False).astype(float)
        hit = out.quantity.str.startswith(prefix) & (ts.isna() | np.isclose(ts, float(row.ts_ns.iloc[0])))
        if hit.any():
            pct = float(row.sampling_percentile.iloc[0])
            out.loc[hit, "sampling_percentile"] = pct
            out.loc[hit, "sampling_verdict"] = "consistent" if 2.5 <= pct <= 97.5 else "inconsistent"
    return out


# QPT rows judged also by the sampling distribution of the paper's comparison (issue 19, §4).
QPT_SAMPLING_ROWS = "max |F_gate(Qa Wah-Wah RB, {params}) - F_gate(true idle)|, tg = {tg} ns"


def with_qpt_sampling(rows: pd.DataFrame, summary: pd.DataFrame, tg_ns: float) -> pd.DataFrame:
    """QPT scorecard rows with ``sampling_percentile``: where the paper's "indistinguishable" (dF = 0) falls in the
    distribution, over repeats of the protocol, of the paper's estimator's F_gate(Wah-Wah) - F_gate(true idle)
    averaged over the idle grid (qpt_distribution_summary.csv, t_idle_us = -1), and ``sampling_verdict``:
    consistent when inside the central 95 %, else inconsistent. Rows of other t_g are left as they are."""
    out = rows.copy()
    for col, empty in (("sampling_percentile", np.nan), ("sampling_verdict", "")):
        if col not in out:
            out[col] = empty
    grid = summary[(summary.estimator == "lsq") & (summary.t_idle_us < 0) & (summary.scenario == "wahwah_rb")]
    for _, r in grid.iterrows():
        hit = out.quantity == QPT_SAMPLING_ROWS.format(params=r.parameters, tg=f"{tg_ns:g}")
        if hit.any():
            out.loc[hit, "sampling_percentile"] = float(r.sampling_percentile)
            out.loc[hit, "sampling_verdict"] = "consistent" if 2.5 <= r.sampling_percentile <= 97.5 else "inconsistent"
    return out
