"""Calibrating a chip on its measurement files: the inference stage's fit, shared by rule ``inference_fit``
and ``wahwah calibrate``.

:func:`fit_posterior` is the stage's fit (global Sobol stage and local fits on ``threads`` forked
processes, Laplace posterior, importance check, observables at posterior draws); the tables and the
calibrated device file it writes are :func:`posterior_table`, :func:`samples_table` and
:func:`calibrated_device_text`. :func:`problem_from_measurements` builds the inference problem of a
device and measurement files (``config.measurements``): the pulses as the files say they were
played, the strobe trains' settings, SPAM-corrected populations (ideal readout chain).
"""

from __future__ import annotations

import copy
import dataclasses
import multiprocessing

import numpy as np
import pandas as pd
import yaml

from wahwah.analysis.inference import (MeasurementChain, Problem, fit, observable_spread, problem_from_config, profile,
                                      summary)
from wahwah.config.configtools import ConfigError
from wahwah.config.measurements import Measurements
from wahwah.control.landscape import make_panel
from wahwah.control.optimal import quality
from wahwah.physics.device import resolve
from wahwah.physics.parameters import PARAMETERS, supplement_values, with_parameters
from wahwah.physics.pulses import MHZ_PER_RAD_NS

_PROBLEM: Problem | None = None  # the problem the forked workers evaluate (set before the pool forks)


def _cost(z):
    return _PROBLEM.cost(z)


def fit_posterior(problem: Problem, inference: dict, threads: int = 1, log=print) -> tuple[dict, dict]:
    """(fit result, JSON-ready posterior with ``spread``) of ``problem``; ``inference``: config ``inference``."""
    global _PROBLEM
    if threads <= 1:  # in this process: no fork (a process with other threads, such as a test runner's, may
        # hold a lock at the fork that its child then waits on forever)
        result = fit(problem, inference["fit"], costs=lambda zs: np.array([problem.cost(z) for z in zs]), log=log)
    else:
        _PROBLEM = problem
        with multiprocessing.get_context("fork").Pool(threads) as pool:
            result = fit(problem, inference["fit"], costs=lambda zs: np.array(pool.map(_cost, list(zs))), log=log)
    post = summary(problem, result)
    post["spread"] = observable_spread(problem, result, inference["predictive"]["draws"] * 2,
                                       inference["fit"]["seed"] + 2)
    return result, post


def posterior_table(post: dict) -> pd.DataFrame:
    """One row per parameter: prior, Laplace posterior mean and sd, importance-sampling mean and sd."""
    return pd.DataFrame({"parameter": post["parameters"], "prior_centre": post["prior_centre"],
                         "prior_width": post["prior_width"], "posterior_mean": post["posterior_mean"],
                         "posterior_sd": post["posterior_sd"], "unit": post["unit"],
                         "importance_mean": post["importance"]["mean"], "importance_sd": post["importance"]["sd"]})


def samples_table(problem: Problem, result: dict) -> pd.DataFrame:
    """The global stage's points (stage ``global``) and the importance draws with their weights."""
    sample = pd.DataFrame(problem.centre + problem.width * result["sample_z"], columns=list(problem.names))
    sample["cost"] = result["sample_cost"]
    imp = result["importance"]
    draws = pd.DataFrame(imp["theta"], columns=list(problem.names))
    draws["cost"], draws["weight"] = imp["cost"], imp["weights"]
    return pd.concat([sample.assign(stage="global"), draws.assign(stage="importance")], ignore_index=True)


def calibrated_device(raw: dict, post: dict) -> dict:
    """The device mapping with the posterior mean written in."""
    return with_parameters(raw, dict(zip(post["parameters"], post["posterior_mean"])))


def calibrated_device_text(raw: dict, post: dict, table: str, written_by: str) -> str:
    """The calibrated device file: a header naming the posterior mean, then the YAML mapping."""
    header = (f"# {raw['name']} with the inference stage's posterior mean ({table}): "
              + ", ".join(f"{n} = {v:.5g}" for n, v in zip(post["parameters"], post["posterior_mean"]))
              + f".\n# {written_by}\n")
    return header + yaml.safe_dump(calibrated_device(raw, post), sort_keys=False)


def ideal_chain() -> MeasurementChain:
    """The readout chain of SPAM-corrected populations: the measured populations are the true ones (folded)."""
    beta = np.array([[0.78, 0.0, 0.37], [-0.41, 0.0, 0.48]])  # any invertible readout, calibrated exactly
    return MeasurementChain({"qa": beta, "qb": beta}, {"qa": beta, "qb": beta},
                            (np.eye(3), np.eye(3)[[1, 0, 2]], np.eye(3)[[0, 2, 1]]))


def measurement_config(run: dict, m: Measurements, parameters: list[dict]) -> dict:
    """The run config of a calibration: ``run`` (schema-validated) with the files' pulses as played, the strobe
    trains' settings, ``parameters`` ({name, width}) and the files' fit rows as ``inference.observations``."""
    cfg = copy.deepcopy(run)
    table = {(r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]): r
             for r in cfg["pulses"]["table"]}
    for key, (row, _) in m.pulses.items():
        table[key] = {**table.get(key, {}), **row}
    cfg["pulses"]["table"] = list(table.values())
    s = {k: v for k, v in m.strobe.items() if k != "where"}
    cfg["stroboscopic"] = {**cfg["stroboscopic"], **s,
                           "phase_step_deg": {**cfg["stroboscopic"].get("phase_step_deg", {}), **s.get("phase_step_deg", {})}}
    cfg["inference"] = {**cfg["inference"], "parameters": parameters, "observations": m.observations()}
    return cfg


def problem_from_measurements(cfg: dict, raw: dict, centres: dict | None = None) -> Problem:
    """The inference problem of :func:`measurement_config`'s ``cfg`` on device ``raw``, ideal readout chain;
    ``centres`` {name: value} replaces the device file's prior centre. ConfigError if a pulse the model plays
    (Q_a's DRAG and Wah-Wah, Q_b's DRAG, pi and pi/2, at the strobe bias point and t_g) is in neither the
    files nor the config's pulse table."""
    s = cfg["stroboscopic"]
    table = {(r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]): r
             for r in cfg["pulses"]["table"]}
    for target, envelope in (("qa", "drag"), ("qa", "wahwah"), ("qb", "drag")):  # what observables.simulate plays
        for theta in ("pi", "pi/2"):
            row = table.get((s["bias_point"], float(s["tg_ns"]), target, envelope, theta), {})
            if "beta_ns" not in row:
                raise ConfigError(f"measurement files: the strobe experiments' model plays the {target} {envelope} "
                                  f"{theta} pulse at bias point {s['bias_point']}, t_g = {s['tg_ns']:g} ns, which no "
                                  "strobe or phase row gives; allowed: such a row, or the pulse in a --config file's "
                                  "pulses.table (e.g. --config config/config.yaml for the paper's Table S3)")
    problem = problem_from_config(cfg, raw, ideal_chain())
    if centres:
        problem = dataclasses.replace(problem, centre=np.array([centres.get(n, c) for n, c in
                                                                zip(problem.names, problem.centre)]))
    return problem


def predicted(problem: Problem, post: dict, names) -> dict[str, dict]:
    """Held-out observables of the fit: the posterior-mean value and the 16-84 % range over posterior draws
    ({name: {"value", "low", "high"}}), from the same model as the fit's observables."""
    names = list(names)
    if not names:
        return {}
    wide = dataclasses.replace(problem, observations=tuple(names))
    mean = wide.predict(dict(zip(problem.names, post["posterior_mean"])))
    rng = np.random.default_rng(0)
    theta = rng.multivariate_normal(post["posterior_mean"], np.array(post["covariance"]), size=len(post["spread"]["draws"]))
    low, _ = problem.bounds()
    z = np.maximum((theta - problem.centre) / problem.width, low)
    draws = [wide.predict(problem.theta(x)) for x in z]
    out = {}
    for n in names:
        vals = np.array([d[n] for d in draws])
        out[n] = {"value": mean[n], "low": float(np.percentile(vals, 16)), "high": float(np.percentile(vals, 84))}
    return out


def posterior_draws(raw: dict, posterior: dict, draws: int, seed: int) -> list[dict]:
    """``draws`` device mappings of the Laplace posterior (``posterior.json``) about ``raw``, the device file with
    the posterior mean written in: each parameter moved by (draw - mean), so an offset parameter is not counted twice.
    Raise ValueError if ``raw`` does not carry the posterior mean (another device, or the uncalibrated one)."""
    names, mean = posterior["parameters"], np.array(posterior["posterior_mean"], float)
    unknown = [n for n in names if n not in PARAMETERS]
    if unknown:
        raise ValueError(f"unknown parameters {unknown}; allowed: {sorted(PARAMETERS)}")
    now = supplement_values(raw, names)
    for n, m in zip(names, mean):
        if PARAMETERS[n].lower == 0.0 and abs(now[n] - m) > 1e-4 * max(abs(m), 1e-9):
            raise ValueError(f"the device has {n} = {now[n]:.6g}, the posterior mean is {m:.6g}: pass the device "
                             "file written with this posterior (wahwah calibrate's <name>_calibrated.yaml)")
    theta = np.random.default_rng(seed).multivariate_normal(mean, np.array(posterior["covariance"], float), size=draws)
    lower = np.array([PARAMETERS[n].lower for n in names])
    theta = np.maximum(theta, np.where(np.isfinite(lower), lower + 1e-6, -np.inf))  # a coupling stays positive
    return [with_parameters(raw, {n: now[n] + (t - m) for n, t, m in zip(names, row, mean)}) for row in theta]


def design_interval(raws: list[dict], bias_point: int, tg_ns: float, theta: str, pulses: dict, numerics: dict,
                    landscape_settings: dict, designed: dict) -> dict[str, dict]:
    """max_phi P2b and gate error of each pulse of ``designed`` {name: (A_m, f_m MHz, beta ns, A_theta MHz)}, played
    as designed on each device mapping of ``raws`` (posterior draws): {name: {quantity: {median, low, high, values}}}
    with the 16-84 % range."""
    values = {name: {"max_P2b": [], "gate_error": []} for name in designed}
    for raw in raws:
        panel = make_panel(resolve(raw, bias_point), tg_ns, theta, pulses, numerics, landscape_settings)
        for name, (am, fm, beta, a) in designed.items():
            q = quality(panel, panel.shape(am, fm, beta), a / MHZ_PER_RAD_NS)
            for key in ("max_P2b", "gate_error"):
                values[name][key].append(q[key])
    return {name: {key: {"median": float(np.median(v)), "low": float(np.percentile(v, 16)),
                         "high": float(np.percentile(v, 84)), "values": v} for key, v in per.items()}
            for name, per in values.items()}


def profile_table(problem: Problem, post: dict, settings: dict, log=print) -> pd.DataFrame:
    """The likelihood profile along ``settings['parameter']`` (config ``inference.profile``) from the best fit of
    ``post``: value, cost, delta cost, the Laplace parabola and the other parameters re-fitted at each value."""
    best = min(post["fits"], key=lambda f: f["cost"])
    i = problem.names.index(settings["parameter"])
    mean, sd = post["posterior_mean"][i], post["posterior_sd"][i]
    points = profile(problem, np.array(best["z"]), settings["parameter"], settings["span"], settings["points"],
                     settings["max_nfev"], sd, log=log)
    return pd.DataFrame([{"parameter": settings["parameter"], "value": pt["value"], "cost": pt["cost"],
                          "delta_cost": pt["cost"] - best["cost"], "laplace_delta_cost": 0.5 * ((pt["value"] - mean) / sd) ** 2,
                          **{f"profiled_{n}": problem.centre[j] + problem.width[j] * pt["z"][j]
                             for j, n in enumerate(problem.names) if j != i}}
                         for pt in points])


def variant_fits(problem: Problem, post: dict, inference: dict, extensions=(), discrepancy_groups: dict | None = None,
                 log=print) -> list[dict]:
    """The model variants of a calibration beside its product fit ``post`` (JSON-ready, one dict per model):
    the product model ('calibrated'), each extension {name, switch, centre, width} fitted with the couplings on
    the coupled-pair observables (:func:`wahwah.analysis.model_comparison.fit_model`), and, if
    ``discrepancy_groups`` {observation name: group} is given, the model-discrepancy variant
    (:func:`wahwah.analysis.inference_loo.fit_variant`, one inflation per group, prior scale
    ``inference.loo.discrepancy.prior_sd_log``). Each warm-starts at the product optimum; each carries the
    Laplace log-evidence (nan for the discrepancy variant) and ``n_parameters``."""
    from wahwah.analysis.inference_loo import DISCREPANCY, fit_variant
    from wahwah.analysis.model_comparison import fit_model

    warm = np.array(min(post["fits"], key=lambda f: f["cost"])["z"])
    fits = [fit_model(problem, v, inference["fit"], warm, post, log=log) for v in (None, *extensions)]
    if discrepancy_groups is not None:
        out = fit_variant(problem, DISCREPANCY, inference["fit"], inference["loo"]["discrepancy"]["prior_sd_log"],
                          warm, log=log, group_by=discrepancy_groups.__getitem__)
        fits.append({**out, "switch": "", "n_parameters": len(problem.names) + len(out["inflation"]),
                     "log_evidence": float("nan")})
    return fits


def variants_table(fits: list[dict]) -> pd.DataFrame:
    """One row per model of :func:`variant_fits`: model, switch, n_obs, n_parameters, chi2 of the fit rows,
    Laplace log-evidence and its difference to the product model's, each parameter's mean and sd, and each
    group's chi2, inflation s_g and sd of log s_g (discrepancy)."""
    base = next(f["log_evidence"] for f in fits if f["variant"] == "calibrated")
    rows = []
    for f in fits:
        row = {"model": f["variant"], "switch": f.get("switch", ""), "n_obs": f["n_fitted"],
               "n_parameters": f["n_parameters"], "chi2": f["chi2_fitted"], "log_evidence_laplace": f["log_evidence"],
               "delta_log_evidence": f["log_evidence"] - base}
        for n, m, s in zip(f["parameters"], f["mean"], f["sd"]):
            row[f"mean_{n}"], row[f"sd_{n}"] = m, s
        for g, c in f["chi2_by_group"].items():
            row[f"chi2_{g}"] = c
        for g, v in f["inflation"].items():
            row[f"inflation_{g}"], row[f"log_inflation_sd_{g}"] = v["s"], v["log_s_sd"]
        rows.append(row)
    return pd.DataFrame(rows)
