"""Candidate missing physics judged held out (issue 20 §2): each device extension fitted like the couplings.

* A variant (config ``inference.model_comparison.variants``) switches one device extension on
  (:data:`SWITCHES`: the switch's parameter and the observables that simulate it) and adds its
  parameter, with its Gaussian prior, to the inference problem: :func:`extended_problem`. It is fitted
  on the same training observations as the calibrated model by the stage's machinery
  (:func:`wahwah.analysis.inference_loo.fit_variant`: global + local fit, warm start at the calibrated
  optimum, Laplace posterior, importance check), then predicts the held-out numbers as the LOO variants do.
* Beside them: the supplement's model (the prior centre, nothing fitted) and the calibrated model (the
  inference stage's posterior).
* Evidence: the Laplace log-evidence on the training data,
  log Z = -min cost + (1/2) log det Sigma_z - sum_i log(sqrt(2 pi) sigma_i)
  (cost = (chi2 + |z|^2) / 2, Sigma_z the posterior covariance in prior-standardised coordinates; for the
  supplement, nothing fitted: -chi2/2 - sum_i log(sqrt(2 pi) sigma_i)), and BIC = chi2 + k ln n.
Held-out quantities (RB, QPT) never enter a fit: the problem refuses them (``check_held_out``).
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np
import pandas as pd

from wahwah.analysis.inference import Problem, check_held_out, measured_values
from wahwah.analysis.inference_loo import GROUPS, QUANTITIES, chi2, fit_variant, group_of
from wahwah.experiments import bus
from wahwah.experiments.observables import beta_gate_times, simulate
from wahwah.physics.parameters import with_parameters

SUPPLEMENT, CALIBRATED = "supplement", "calibrated"
# switch -> (its parameter, the observables that simulate it: simulate(setup, raw, ends, gate_times) -> dict)
# (line: the product model's observables, whose every pulse passes the device's drive line)
SWITCHES: dict[str, tuple[str, Callable]] = {"bus": ("bus_coupling_MHz", bus.simulate),
                                             "line": ("log10_line_bandwidth_MHz", simulate)}
# prior centres a switch's parameter may take (log10 MHz for the line: 10 MHz to 10 GHz, the AWG model's range)
CENTRE_RANGE = {"line": (1.0, 4.0)}


@dataclasses.dataclass(frozen=True)
class Extended(Problem):
    """The inference :class:`Problem` whose observables come from a switch's simulator (``simulator``)."""

    simulator: Callable = None

    def predict(self, theta: dict[str, float]) -> dict[str, float]:
        return measured_values(self.simulator(self.setup, with_parameters(self.raw, theta), self.ends,
                                              beta_gate_times(self.observations)), self.chain)


def extended_problem(problem: Problem, switch: str, centre: float, width: float) -> Extended:
    """``problem`` with the parameter of ``switch`` appended (Gaussian prior ``centre``, ``width``)."""
    name, simulator = SWITCHES[switch]
    check_held_out(problem.observations)
    fields = {f.name: getattr(problem, f.name) for f in dataclasses.fields(Problem)}
    fields.update(names=tuple(problem.names) + (name,), centre=np.append(problem.centre, float(centre)),
                  width=np.append(problem.width, float(width)))
    return Extended(**fields, simulator=simulator)


def log_evidence(problem: Problem, cost: float, cov: np.ndarray | None) -> float:
    """Laplace log-evidence (module docstring) from the minimum ``cost`` and the covariance (parameter units;
    None: nothing fitted, ``cost`` = chi2 / 2)."""
    norm = float(np.sum(np.log(np.sqrt(2 * np.pi) * problem.sigma)))
    if cov is None:
        return -cost - norm
    cov_z = np.asarray(cov, float) / np.outer(problem.width, problem.width)
    return -cost + 0.5 * float(np.linalg.slogdet(cov_z)[1]) - norm


def supplement_fit(problem: Problem) -> dict:
    """The supplement's model in the JSON form of ``fit_variant`` (mean = prior centre, zero covariance)."""
    values = problem.predict(problem.theta(np.zeros(len(problem.names))))
    by_group = {}
    for n in problem.observations:
        by_group.setdefault(group_of(n), []).append(n)
    total = chi2(problem, values, problem.observations)
    p = len(problem.names)
    return {"variant": SUPPLEMENT, "dropped": "", "dropped_label": "", "observations": list(problem.observations),
            "parameters": list(problem.names), "mean": problem.centre.tolist(), "sd": [0.0] * p,
            "covariance": np.zeros((p, p)).tolist(), "importance_ess": float("nan"), "chi2_fitted": total,
            "n_fitted": len(problem.observations), "chi2_dropped": float("nan"), "n_dropped": 0,
            "chi2_by_group": {g: chi2(problem, values, names) for g, names in by_group.items()},
            "training_cost": 0.5 * total, "inflation": {}, "model_values": values,
            "log_evidence": log_evidence(problem, 0.5 * total, None), "n_parameters": 0}


def fit_model(problem: Problem, variant: dict | None, settings: dict, warm_z: np.ndarray, reference: dict,
              log=print) -> dict:
    """One row's fit (JSON-ready): ``variant`` None is the calibrated model (``reference``: posterior.json),
    else a config variant (name, switch, centre, width) fitted with the couplings, warm-started at ``warm_z``
    (the calibrated optimum) with the switch's parameter at its prior centre."""
    if variant is None:
        out = fit_variant(problem, "all", settings, 1.0, warm_z, log=log, reference=reference)
        out["variant"], target = CALIBRATED, problem
    else:
        target = extended_problem(problem, variant["switch"], variant.get("centre", 0.0), variant["width"])
        out = fit_variant(target, "all", settings, 1.0, np.append(warm_z, 0.0), log=log)
        out["variant"] = variant["name"]
    z = (np.asarray(out["mean"]) - target.centre) / target.width
    best = 0.5 * (out["chi2_fitted"] + float(np.sum(z**2)))
    check_held_out(out["observations"])
    return {**out, "switch": "" if variant is None else variant["switch"], "n_parameters": len(target.names),
            "log_evidence": log_evidence(target, best, out["covariance"])}


def leakage_check(problem: Problem, fit: dict) -> dict[str, float]:
    """Q_b's leakage per Q_a DRAG pulse at ``fit``'s posterior mean, on the pair and in the product model
    (:func:`wahwah.experiments.bus.qb_leakage_per_qa_pulse`): how much of it the product-model RB misses."""
    from wahwah.physics.device import resolve

    raw = with_parameters(problem.raw, dict(zip(fit["parameters"], fit["mean"])))
    return bus.qb_leakage_per_qa_pulse(problem.setup, resolve(raw, problem.setup.strobe["bias_point"]))


def comparison_table(fits: list[dict], predictive: pd.DataFrame) -> pd.DataFrame:
    """``results/tables/model_comparison.csv``: one row per model (supplement, calibrated, each variant).

    Columns: model, switch, parameter means and sds, training chi2 and n_obs, the number of parameters,
    the Laplace log-evidence and BIC, each group's chi2, Q_b's leakage per Q_a DRAG pulse on the pair and in
    the product model (:func:`leakage_check`), then each :data:`QUANTITIES` value at the posterior
    mean with the 68 % interval of the draws around it (reduced counts, common sequences), and the paper's
    value and sd.
    """
    from wahwah.analysis.predictions import HELD_OUT, _interval  # the inference stage's interval rule

    rows = []
    for f in fits:
        n = f["n_fitted"]
        row = {"model": f["variant"], "switch": f.get("switch", ""), "n_obs": n, "n_parameters": f["n_parameters"],
               "chi2": f["chi2_fitted"], "log_evidence_laplace": f["log_evidence"],
               "bic": f["chi2_fitted"] + f["n_parameters"] * np.log(n), "importance_ess": f["importance_ess"]}
        for name, m, s in zip(f["parameters"], f["mean"], f["sd"]):
            row[f"mean_{name}"], row[f"sd_{name}"] = m, s
        for g in GROUPS:
            row[f"chi2_{g}"] = f["chi2_by_group"].get(g, float("nan"))
        row.update(f.get("leakage_check", {}))
        d = predictive[predictive.variant == f["variant"]]
        by = {(m, q): v for m, q, v in d[["member", "quantity", "value"]].itertuples(index=False)}
        draws = sorted(set(d.member) - {"posterior_mean"})
        for q in QUANTITIES:
            centre = by.get(("posterior_mean", q), float("nan"))
            lo, hi = _interval([by.get((m, q), float("nan")) for m in draws], centre, centre) if draws \
                else (centre, centre)
            row[q], row[f"{q}_ci68_low"], row[f"{q}_ci68_high"] = centre, lo, hi
            row[f"{q}_paper"], row[f"{q}_paper_sd"] = HELD_OUT[q].paper, HELD_OUT[q].paper_sd
        rows.append(row)
    return pd.DataFrame(rows)


def check_config(cfg: dict, configfiles: list[str]) -> None:
    """``inference.model_comparison``'s names: unique, not a reserved model; raise ConfigError naming file and key."""
    from wahwah.config.configtools import ConfigError, file_setting, key_path

    files = [str(f) for f in configfiles]
    seen = set()
    for i, v in enumerate(cfg["inference"]["model_comparison"]["variants"]):
        parts = ["inference", "model_comparison", "variants", i, "name"]
        if v["name"] in (SUPPLEMENT, CALIBRATED) or v["name"] in seen:
            raise ConfigError(f"{file_setting(parts, files, files[-1] if files else '<config>')}: key "
                              f"'{key_path(parts)}': '{v['name']}' is taken; allowed: a name other than "
                              f"{sorted({SUPPLEMENT, CALIBRATED} | seen)}")
        seen.add(v["name"])
        if v["switch"] in CENTRE_RANGE:
            low, high = CENTRE_RANGE[v["switch"]]
            centre = v.get("centre", 0.0)
            if not low <= centre <= high:
                parts = ["inference", "model_comparison", "variants", i, "centre"]
                raise ConfigError(f"{file_setting(parts, files, files[-1] if files else '<config>')}: key "
                                  f"'{key_path(parts)}': {centre} (log10 of the line bandwidth in MHz); allowed: "
                                  f"{low:g} to {high:g} (10 MHz to 10 GHz)")
