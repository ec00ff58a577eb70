"""Held-out numbers of the paper (RB, QPT) from RB and QPT results: the posterior-predictive check.

One function (:func:`held_out_values`) turns tidy RB EPS rows (the columns of
``results/tables/rb_eps.csv``) and tidy QPT rows (``results/tables/qpt.csv``) into every
held-out quantity, for the full stages (the supplement model) and for each reduced member
of the posterior ensemble alike. The paper's values carry an uncertainty argued from its
text: a quoted interval where it gives one (95 % intervals halved by 1.96), +-20 % for
"~", half the last quoted digit otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.analysis.qpt import exact_transfer_matrix, f1_f2, f_gate, leaked
from wahwah.analysis.rb import MODELS, SEM_FLOOR, fit_decays, select_case, select_model
from wahwah.experiments.observables import OBSERVABLES
from wahwah.experiments.rb import KEY_COLUMNS


@dataclass(frozen=True)
class HeldOut:
    """A held-out number: the paper's value and uncertainty (nan: not quoted), unit, source, meaning."""

    paper: float
    paper_sd: float
    unit: str
    source: str
    description: str


NAN = float("nan")
HELD_OUT: dict[str, HeldOut] = {
    "rb_qb_baseline_eps": HeldOut(0.004, 0.0005, "1", "Fig. 3b, main text: minimal 0.4 %",
                                  "standard-RB EPS, Q_b DRAG, t_b = 2 ns (consumed by the noise fit)"),
    "rb_qa_baseline_eps": HeldOut(0.004, 0.0005, "1", "Fig. 3c, main text: minimal 0.4 %",
                                  "standard-RB EPS, Q_a DRAG, t_b = 2 ns"),
    "rb_qb_intercept": HeldOut(-6e-4, 9e-4 / 1.96, "1", "Fig. 3 caption: (-6 +- 9)e-4 (95 %)",
                               "EPS(t_s) intercept at t_s = 0, Q_b DRAG (unweighted line through the first t_s)"),
    "rb_qa_intercept": HeldOut(-7e-4, 9e-4 / 1.96, "1", "Fig. 3 caption: (-7 +- 9)e-4 (95 %)",
                               "EPS(t_s) intercept at t_s = 0, Q_a DRAG (unweighted line through the first t_s)"),
    "rb_qb_alt_drag_eps": HeldOut(0.05, 0.01, "1", "Fig. 3b: ~5 %",
                                  "alternating-RB EPS of Q_b with Q_a DRAG, t_b = t_g + 4 ns (selected model)"),
    "rb_qb_alt_drag_eps_leakage": HeldOut(0.05, 0.01, "1", "Fig. 3b: ~5 %, supplement: leakage-model estimator",
                                          "the same, leakage model (the paper's estimator)"),
    "rb_qb_alt_drag_A": HeldOut(0.33, 0.02, "1", "supplement, RB: A = 0.33 +- 0.02",
                                "its leakage-model asymptote A"),
    "rb_qb_alt_wahwah_eps": HeldOut(0.009, 0.001, "1", "abstract: 0.8-1.0 %",
                                    "alternating-RB EPS of Q_b with Q_a Wah-Wah (Table S3)"),
    "rb_qa_alt_wahwah_eps": HeldOut(0.009, 0.001, "1", "abstract: 0.8-1.0 %",
                                    "alternating-RB EPS of Q_a Wah-Wah (Table S3) with Q_b DRAG"),
    "rb_qb_alt_wahwah_A": HeldOut(0.5, 0.05, "1", "supplement, RB: A = 0.50 +- 0.05",
                                  "standard-model A, Q_b alternating with Q_a Wah-Wah (Table S3)"),
    "rb_qb_standard_A": HeldOut(0.5, 0.05, "1", "supplement, RB: A = 0.50 +- 0.05",
                                "standard-model A, Q_b standard RB"),
    "qpt_wahwah_max_diff": HeldOut(0.0, 0.01, "1", "Fig. 4: Wah-Wah RB indistinguishable from true idling",
                                   "max over t_i of |F_gate(Q_a Wah-Wah RB, Table S3) - F_gate(true idle)|, exact process"),
    "qpt_drag_shortfall": HeldOut(NAN, NAN, "1", "Fig. 4: DRAG RB deteriorates F_gate at short t_i",
                                  "max over t_i of F_gate(true idle) - F_gate(Q_a DRAG RB), exact process"),
    "qpt_drag_F1_shortfall": HeldOut(NAN, NAN, "1", "Fig. S5: the DRAG loss is leakage",
                                     "F1(true idle) - F1(DRAG RB) at the worst t_i"),
    "qpt_drag_F2_shortfall": HeldOut(NAN, NAN, "1", "Fig. S5", "F2(true idle) - F2(DRAG RB) at the worst t_i"),
    "qpt_drag_P_leak": HeldOut(NAN, NAN, "1", "Fig. S5", "leaked population P_leak under DRAG RB at the worst t_i"),
}


SELECTION = ("standard_spam", "leakage_spam")  # the families ``select_model`` chooses between
# Further fits :func:`held_out_values` reads, by (target, mode, target envelope, other envelope); a case not
# listed here is not read at all (Q_a's side of alternating RB with Q_a DRAG)
HELD_OUT_FITS = {("qb", "standard", "drag", "none"): ("standard",), ("qa", "standard", "drag", "none"): (),
                 ("qb", "alternating", "drag", "drag"): ("leakage",),
                 ("qb", "alternating", "drag", "wahwah"): ("standard",), ("qa", "alternating", "wahwah", "drag"): ()}


def held_out_models(key: dict) -> tuple[str, ...]:
    """The models :func:`held_out_values` needs fitted for a case key (the selection's two and its own)."""
    extra = HELD_OUT_FITS.get(tuple(key.get(c) for c in ("target", "mode", "target_envelope", "other_envelope")))
    return () if extra is None else SELECTION + extra


def eps_rows(decays: pd.DataFrame, models=None) -> pd.DataFrame:
    """rb_eps-like rows (``model``, ``selected``, ``eps``, ``A`` per case key and t_s) from mean decays.

    Fits of each model to the mean fidelity, weighted by its SEM (floored), and the
    figures' selection rule between the amplitude-free families. ``models``: None fits every
    model of every case; a function of the case key (a dict) gives the models to fit there (e.g.
    :func:`held_out_models`; with none, the case has no rows). The cases of one model and length
    are fitted in one batch (``fit_decays``: the fits of ``fit_decay``, case by case).
    """
    keys = [c for c in KEY_COLUMNS if c in decays]
    cases = []  # (key, names, n, f, sigma)
    for key, grp in decays.groupby(keys, sort=False):
        names = tuple(MODELS) if models is None else models(dict(zip(keys, key)))
        if names:
            g = grp.sort_values("n_pi2")
            cases.append((key, names, g.n_pi2.to_numpy(float), g.fidelity_mean.to_numpy(float),
                          np.maximum(g.fidelity_sem.to_numpy(float), SEM_FLOOR)))
    fits = [{} for _ in cases]
    for name in MODELS:
        for size in sorted({len(c[2]) for c in cases}):
            batch = [i for i, c in enumerate(cases) if name in c[1] and len(c[2]) == size]
            if batch:
                ns, fs, sigmas = (np.array([cases[i][j] for i in batch]) for j in (2, 3, 4))
                out = fit_decays(ns, fs, name, sigmas)
                for i, fit in zip(batch, out):
                    fits[i][name] = fit
    rows = []
    for (key, names, *_), fit in zip(cases, fits):
        chosen = select_model(fit)
        for name in names:
            rows.append({**dict(zip(keys, key)), "model": name, "selected": name == chosen, "eps": fit[name]["eps"],
                         "A": fit[name]["A"]})
    return pd.DataFrame(rows)


def qpt_rows(t_idle_ns: np.ndarray, channels: dict[str, np.ndarray]) -> pd.DataFrame:
    """qpt-like rows (scenario, t_idle_ns, F_gate, F1, F2, P_leak) of exact outputs (n_seq, n_t, 4, d, d) per scenario."""
    rows = []
    for scenario, out in channels.items():
        mean = out.mean(axis=0)  # the process is linear: average the outputs over sequences
        for t, o in zip(t_idle_ns, mean):
            r = exact_transfer_matrix(o)
            f1, f2 = f1_f2(r)
            rows.append({"scenario": scenario, "t_idle_ns": float(t), "F_gate": f_gate(r), "F1": f1, "F2": f2,
                         "P_leak": leaked(r)})
    return pd.DataFrame(rows)


def _pick(eps: pd.DataFrame, target: str, mode: str, target_env: str, other_env: str, model: str | None = None,
          target_params: str | None = None, other_params: str | None = None) -> pd.DataFrame:
    """Rows of one case sorted by t_s, of the selected fit (``model`` None) or of ``model``."""
    sel = select_case(eps, target, mode, target_env, other_env, target_params, other_params)
    return sel[sel.selected] if model is None else sel[sel.model == model]


def first(sel: pd.DataFrame, column: str = "eps") -> float:
    """The value at the shortest t_s (rows sorted by t_s), nan if there is none."""
    return float(sel[column].iloc[0]) if len(sel) else NAN


def _intercept(sel: pd.DataFrame, points: int) -> float:
    sel = sel.iloc[:points]
    return float(np.polyfit(sel.ts_ns.to_numpy(), sel.eps.to_numpy(), 1)[1]) if len(sel) >= 2 else NAN


def held_out_values(eps: pd.DataFrame, qpt: pd.DataFrame, intercept_points: int) -> dict[str, float]:
    """Every :data:`HELD_OUT` number from rb_eps-like rows (one t_g, one Pauli set) and qpt-like rows (one t_g).

    ``qpt``: scenarios ``true_idle``, ``drag_rb``, ``wahwah_rb`` (Table S3 pulses; a missing scenario gives
    nan); intercepts over the first ``intercept_points`` step times.
    """
    qb_std = _pick(eps, "qb", "standard", "drag", "none")
    qa_std = _pick(eps, "qa", "standard", "drag", "none")
    out = {
        "rb_qb_baseline_eps": first(qb_std), "rb_qa_baseline_eps": first(qa_std),
        "rb_qb_intercept": _intercept(qb_std, intercept_points), "rb_qa_intercept": _intercept(qa_std, intercept_points),
        "rb_qb_alt_drag_eps": first(_pick(eps, "qb", "alternating", "drag", "drag")),
        "rb_qb_alt_drag_eps_leakage": first(_pick(eps, "qb", "alternating", "drag", "drag", "leakage")),
        "rb_qb_alt_drag_A": first(_pick(eps, "qb", "alternating", "drag", "drag", "leakage"), "A"),
        "rb_qb_alt_wahwah_eps": first(_pick(eps, "qb", "alternating", "drag", "wahwah", other_params="paper")),
        "rb_qa_alt_wahwah_eps": first(_pick(eps, "qa", "alternating", "wahwah", "drag", target_params="paper")),
        "rb_qb_alt_wahwah_A": first(_pick(eps, "qb", "alternating", "drag", "wahwah", "standard", other_params="paper"),
                                    "A"),
        "rb_qb_standard_A": first(_pick(eps, "qb", "standard", "drag", "none", "standard"), "A"),
    }
    true = qpt[qpt.scenario == "true_idle"].set_index("t_idle_ns").sort_index()
    ww = qpt[qpt.scenario == "wahwah_rb"].set_index("t_idle_ns").sort_index()
    drag = qpt[qpt.scenario == "drag_rb"].set_index("t_idle_ns").sort_index()
    out["qpt_wahwah_max_diff"] = float((ww.F_gate - true.F_gate.reindex(ww.index)).abs().max()) if len(ww) else NAN
    short = true.F_gate.reindex(drag.index) - drag.F_gate
    if not len(short):
        return {**out, **dict.fromkeys(("qpt_drag_shortfall", "qpt_drag_F1_shortfall", "qpt_drag_F2_shortfall",
                                        "qpt_drag_P_leak"), NAN)}
    worst = short.idxmax()
    out.update({"qpt_drag_shortfall": float(short.max()),
                "qpt_drag_F1_shortfall": float(true.F1[worst] - drag.F1[worst]),
                "qpt_drag_F2_shortfall": float(true.F2[worst] - drag.F2[worst]),
                "qpt_drag_P_leak": float(drag.P_leak[worst])})
    return out


def members(posterior: dict, settings: dict) -> list[dict]:
    """The ensemble the predictive rule simulates (:func:`partition` spreads it over jobs).

    ``posterior_mean`` and ``supplement`` with the stages' full counts (the calibrated value, and the
    supplement by the same method, beside the stages' own result); at reduced counts the
    posterior mean again, the supplement (prior centre), ``draws`` posterior draws (Laplace
    Gaussian, ``settings['seed']``; couplings kept positive) for the 68 % intervals, and each
    parameter at its prior centre +- 1 prior width (the sensitivity chart).
    """
    names, mean, centre, width = (posterior[k] for k in ("parameters", "posterior_mean", "prior_centre", "prior_width"))
    theta = lambda values: dict(zip(names, map(float, values)))  # noqa: E731
    out = [{"name": "posterior_mean", "kind": "posterior_mean", "full": True, "theta": theta(mean)},
           {"name": "supplement", "kind": "supplement", "full": True, "theta": theta(centre)},
           {"name": "posterior_mean_reduced", "kind": "posterior_mean", "full": False, "theta": theta(mean)},
           {"name": "supplement_reduced", "kind": "supplement", "full": False, "theta": theta(centre)}]
    rng = np.random.default_rng(settings["seed"])
    draws = rng.multivariate_normal(mean, posterior["covariance"], size=settings["draws"])
    positive = np.array([u == "1" for u in posterior["unit"]])  # couplings
    draws[:, positive] = np.abs(draws[:, positive])
    out += [{"name": f"draw_{k}", "kind": "draw", "full": False, "theta": theta(d)} for k, d in enumerate(draws, 1)]
    for j, n in enumerate(names):
        for sign, tag in ((1, "plus"), (-1, "minus")):
            v = np.array(centre, float)
            v[j] += sign * width[j]
            out.append({"name": f"sensitivity_{n}_{tag}", "kind": "sensitivity", "full": False, "theta": theta(v),
                        "parameter": n, "sign": sign})
    return out


FULL_COST = 8.0  # a full-count member costs about this many reduced ones (benchmarks of inference_predict)


def partition(items: list[dict], chunks: int) -> list[list[dict]]:
    """``items`` (members) spread over ``chunks`` jobs of about equal cost (greedy, largest first; deterministic).

    A reduced member with a full member's parameters joins that member's job (it reuses its RB).
    """
    loads, out, home = [0.0] * chunks, [[] for _ in range(chunks)], {}
    for item in sorted(items, key=lambda m: -(FULL_COST if m["full"] else 1.0)):
        theta = tuple(sorted(item["theta"].items()))
        c = home[theta] if not item["full"] and theta in home else int(np.argmin(loads))
        if item["full"]:
            home.setdefault(theta, c)
        out[c].append(item)
        loads[c] += FULL_COST if item["full"] else 1.0
    return out


# Headline numbers of the sensitivity chart: train observables and held-out numbers, by name
HEADLINES = ("fig2_drag_pi_leaked_fraction", "rb_qb_baseline_eps", "rb_qa_baseline_eps", "rb_qb_alt_drag_eps",
             "rb_qb_alt_wahwah_eps", "rb_qb_alt_drag_A", "qpt_drag_shortfall", "phase_qb_wahwah_pi_deg",
             "phase_qb_wahwah_pi2_deg", "phase_qa_drag_pi_deg")
CONSUMED = {"rb_qb_baseline_eps": "decoherence.correlation_time_us.qb"}  # held out of the inference, fitted by the noise fit


def _interval(values: np.ndarray, reference: float, centre: float) -> tuple[float, float]:
    """68 % interval: ``centre`` plus the 16th / 84th percentiles of ``values`` - ``reference``."""
    d = np.asarray(values, float) - reference
    d = d[np.isfinite(d)]
    return (centre + np.percentile(d, 16), centre + np.percentile(d, 84)) if len(d) else (NAN, NAN)


def predictions_table(posterior: dict, predictive: pd.DataFrame, stage: dict[str, float]) -> pd.DataFrame:
    """``results/tables/predictions.csv``: every train observation and held-out number, both models.

    Train rows: the inference's model values (measured through the readout chain); 68 % interval from
    posterior draws. Held-out rows: supplement = the RB / QPT stages' result (``stage``), calibrated =
    the full-count posterior-mean member; its interval = calibrated + the 16-84 % range of (draw -
    posterior mean) at reduced counts (common sequences: the spread is the parameters').
    """
    rows = []
    draws = posterior["spread"]["draws"]
    for o in posterior["observations"]:
        n = o["name"]
        lo, hi = _interval([d[n] for d in draws], o["calibrated"], o["calibrated"])
        rows.append({"quantity": n, "role": "train", "paper_value": o["value"], "paper_uncertainty": o["sigma"],
                     "supplement_value": o["supplement"], "calibrated_value": o["calibrated"],
                     "calibrated_ci68_low": lo, "calibrated_ci68_high": hi, "unit": OBSERVABLES[n].unit,
                     "source": o.get("source", ""), "description": OBSERVABLES[n].description,
                     "supplement_same_method_value": o["supplement"], "consumed_by_fit": "inference"})
    by = {(m, q): v for m, q, v in predictive[["member", "quantity", "value"]].itertuples(index=False)}
    draw_names = sorted(predictive.member[predictive.kind == "draw"].unique())
    for n, h in HELD_OUT.items():
        calibrated = by.get(("posterior_mean", n), NAN)
        lo, hi = _interval([by.get((d, n), NAN) for d in draw_names], by.get(("posterior_mean_reduced", n), NAN),
                           calibrated)
        rows.append({"quantity": n, "role": "held_out", "paper_value": h.paper, "paper_uncertainty": h.paper_sd,
                     "supplement_value": stage.get(n, NAN), "calibrated_value": calibrated,
                     "calibrated_ci68_low": lo, "calibrated_ci68_high": hi, "unit": h.unit, "source": h.source,
                     "description": h.description, "supplement_same_method_value": by.get(("supplement", n), NAN),
                     "consumed_by_fit": CONSUMED.get(n, "")})
    return pd.DataFrame(rows)


def sensitivity_table(posterior: dict, predictive: pd.DataFrame) -> pd.DataFrame:
    """Change of each headline number at prior centre +- 1 prior width of each parameter (tidy).

    Train observables from the inference's model, held-out numbers from the reduced sensitivity
    members against the reduced supplement member.
    """
    by = {(m, q): v for m, q, v in predictive[["member", "quantity", "value"]].itertuples(index=False)}
    centre_obs = posterior["observables"]["supplement"]
    rows = []
    for j, name in enumerate(posterior["parameters"]):
        width = posterior["prior_width"][j]
        for q in HEADLINES:
            if q in HELD_OUT:
                base = by.get(("supplement_reduced", q), NAN)
                plus, minus = by.get((f"sensitivity_{name}_plus", q), NAN), by.get((f"sensitivity_{name}_minus", q), NAN)
                unit = HELD_OUT[q].unit
            else:
                base = centre_obs[q]
                side = posterior["spread"]["sensitivity"][name]
                plus, minus, unit = side["plus"][q], side["minus"][q], OBSERVABLES[q].unit
            rows.append({"quantity": q, "parameter": name, "prior_width": width, "value_centre": base,
                         "value_minus": minus, "value_plus": plus, "delta_minus": minus - base,
                         "delta_plus": plus - base, "unit": unit})
    return pd.DataFrame(rows)
