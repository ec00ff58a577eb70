"""Calibrating the uncertain couplings on the training measurements: likelihood, fit, posterior.

The model of an observation is :mod:`wahwah.experiments.observables` for a device mapping
with the parameter values written in (:mod:`wahwah.physics.parameters`); populations go
through the measurement chain of the experiment (:class:`MeasurementChain`). The negative
log posterior is half the sum of squares of

    r_i = (model_i - value_i) / sigma_i   (observations),    z_j = (theta_j - centre_j) / width_j   (priors),

Gaussian priors and errors. Fit: the prior box (+-``box`` widths) is covered by a scrambled
Sobol sample (global stage), the best starts are refined by bounded trust-region least
squares in the standardised coordinates z (local stage). The posterior is the Laplace
approximation at the best optimum (covariance (J^T J)^-1, J the Jacobian of the residuals
in z); importance sampling from that Gaussian (weights = exact posterior / Gaussian) checks
it: the effective sample size and the reweighted means and sds say whether it is adequate.
Held-out quantities (RB, QPT) are never observations (:data:`HELD_OUT_PREFIXES`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.analysis.readout import extract_populations, extract_populations_prerotated
from wahwah.config.configtools import ConfigError, file_setting, key_path
from wahwah.control.gateset import select_gate
from wahwah.experiments.observables import (OBSERVABLES, Setup, beta_gate_times, prerotation_maps, procedure_ends,
                                            simulate)
from wahwah.experiments.readout import model_from_table
from wahwah.physics.device import resolve
from wahwah.physics.parameters import EXTENSION_PARAMETERS, PARAMETERS, supplement_values, with_parameters
from wahwah.physics.readout import fold_levels

# Quantities the calibrated model must predict, never fit: every RB and QPT number.
HELD_OUT_PREFIXES = ("rb_", "qpt_")


@dataclass(frozen=True)
class MeasurementChain:
    """Populations as the experiment reads them (supplement, "Extraction of level populations").

    Q_b: voltages <V_I>, <V_Q> = beta_true R_m P after the pre-rotations I, Rx01(pi), Rx12(pi)
    (``prerotations``: their actual population maps, (3, 3) each, from the simulated pulses),
    inverted by unweighted least squares with the calibrated beta and ideal pre-rotations
    (7 equations). Q_a: 3 equations, no pre-rotation.
    """

    beta_true: dict  # transmon -> (2, 3)
    beta_calibrated: dict  # transmon -> (2, 3)
    prerotations: tuple  # (3, 3) population maps of I, Rx01(pi), Rx12(pi) on Q_b, in that order

    def measured(self, transmon: str, populations: np.ndarray) -> np.ndarray:
        p = fold_levels(np.asarray(populations, float))
        if transmon == "qa":
            return extract_populations(self.beta_true["qa"] @ p, self.beta_calibrated["qa"])
        v = np.stack([self.beta_true["qb"] @ (r @ p) for r in self.prerotations])
        return extract_populations_prerotated(v, self.beta_calibrated["qb"])


def measured_values(raw_out: dict, chain: MeasurementChain) -> dict[str, float]:
    """Observation values of :func:`observables.simulate`'s output, populations through ``chain``."""
    out = {k: float(v) for k, v in raw_out.items() if np.ndim(v) == 0}
    p1b0 = chain.measured("qb", np.array([0.5, 0.5, 0.0]))[1]  # the prepared (|0> + i|1>)/sqrt2
    for key, pops in raw_out.items():
        if not key.endswith("_populations_qb"):
            continue
        tag = key[: -len("_populations_qb")]  # e.g. fig2_drag_pi
        qb, qa = chain.measured("qb", pops), chain.measured("qa", raw_out[f"{tag}_populations_qa"])
        out[f"{tag}_P2b"] = float(qb[2])
        out[f"{tag}_P2a"] = float(qa[2])
        out[f"{tag}_leaked_fraction"] = float(qb[2] / p1b0)
    return out


@dataclass(frozen=True)
class Problem:
    """The inference problem: priors, observations, the model and its fixed inputs."""

    names: tuple  # parameter names, in order
    centre: np.ndarray
    width: np.ndarray
    observations: tuple  # observation names, in order
    value: np.ndarray
    sigma: np.ndarray
    setup: Setup
    raw: dict  # the device mapping (prior centre)
    ends: dict  # observables.procedure_ends
    chain: MeasurementChain
    sources: tuple = ()  # where each observation comes from (config ``source``)

    def theta(self, z: np.ndarray) -> dict[str, float]:
        return dict(zip(self.names, self.centre + self.width * np.asarray(z, float)))

    def predict(self, theta: dict[str, float]) -> dict[str, float]:
        """Every observable (measured through the chain) at parameter values ``theta``; Q_a's DRAG beta only at
        the gate times the observations ask for."""
        return measured_values(simulate(self.setup, with_parameters(self.raw, theta), self.ends,
                                        beta_gate_times(self.observations)), self.chain)

    def model(self, z: np.ndarray) -> np.ndarray:
        out = self.predict(self.theta(z))
        return np.array([out[n] for n in self.observations])

    def residuals(self, z: np.ndarray) -> np.ndarray:
        """Observation residuals, then the prior terms: the posterior is exp(-|r|^2 / 2)."""
        return np.concatenate([(self.model(z) - self.value) / self.sigma, np.asarray(z, float)])

    def cost(self, z: np.ndarray) -> float:
        """Negative log posterior (up to a constant) at ``z``."""
        return 0.5 * float(np.sum(self.residuals(z) ** 2))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds in z from each parameter's physical lower bound (a coupling stays positive)."""
        low = np.array([(PARAMETERS[n].lower - c) / w for n, c, w in zip(self.names, self.centre, self.width)])
        return np.where(np.isfinite(low), low + 1e-6, -np.inf), np.full(len(self.names), np.inf)


def check_held_out(observations) -> None:
    """Raise if any held-out quantity (RB, QPT) is an observation of the fit."""
    bad = [n for n in observations if n.startswith(HELD_OUT_PREFIXES)]
    if bad:
        raise ValueError(f"held-out quantities cannot be fitted: {bad}")


def _serial_costs(problem: Problem):
    return lambda zs: np.array([problem.cost(z) for z in zs])


def global_stage(problem: Problem, points: int, box: float, seed: int, costs=None) -> tuple[np.ndarray, np.ndarray]:
    """(z (points + 1, p), cost) of the prior centre and a scrambled Sobol sample of the box |z| <= ``box``.

    ``costs(zs)``: the costs of a stack of points (default: one after the other).
    """
    from scipy.stats import qmc  # imported where used: scipy.stats costs 0.6 s per process

    sample = qmc.Sobol(len(problem.names), scramble=True, seed=seed).random(points)
    low, _ = problem.bounds()
    z = np.maximum(np.vstack([np.zeros(len(problem.names)), box * (2 * sample - 1)]), low)
    return z, np.asarray((costs or _serial_costs(problem))(z), float)


def local_fit(problem: Problem, z0: np.ndarray, max_nfev: int, fixed: dict | None = None) -> dict:
    """Bounded least squares from ``z0``; ``fixed`` {index: z} holds parameters (the profile)."""
    from scipy.optimize import least_squares  # imported where used (0.3 s per process)

    fixed = fixed or {}
    free = [i for i in range(len(problem.names)) if i not in fixed]
    low, high = problem.bounds()

    def full(x):
        z = np.empty(len(problem.names))
        z[free] = x
        for i, v in fixed.items():
            z[i] = v
        return z

    res = least_squares(lambda x: problem.residuals(full(x)), np.asarray(z0, float)[free], method="trf",
                        bounds=(low[free], high[free]), diff_step=1e-3, x_scale=1.0, max_nfev=max_nfev)
    return {"z": full(res.x), "cost": float(res.cost), "jac": res.jac, "residuals": res.fun, "nfev": res.nfev,
            "success": bool(res.success)}


def laplace(problem: Problem, fit: dict) -> tuple[np.ndarray, np.ndarray]:
    """(mean, covariance) of the parameters (their units) in the Laplace approximation at ``fit``."""
    jac = fit["jac"]
    cov_z = np.linalg.pinv(jac.T @ jac)
    return problem.centre + problem.width * fit["z"], cov_z * np.outer(problem.width, problem.width)


def importance_check(problem: Problem, mean: np.ndarray, cov: np.ndarray, draws: int, seed: int,
                     costs=None) -> dict:
    """Importance sampling of the exact posterior from the Laplace Gaussian: ESS, reweighted mean and sd."""
    rng = np.random.default_rng(seed)
    theta = rng.multivariate_normal(mean, cov, size=draws)
    z = (theta - problem.centre) / problem.width
    low, _ = problem.bounds()
    inside = np.all(z > low, axis=1)
    cost = np.full(draws, np.inf)
    if inside.any():
        cost[inside] = (costs or _serial_costs(problem))(z[inside])
    diff = theta - mean
    gauss = 0.5 * np.einsum("ij,jk,ik->i", diff, np.linalg.pinv(cov), diff)
    logw = gauss - cost
    logw -= np.max(logw[np.isfinite(logw)])
    w = np.where(np.isfinite(logw), np.exp(logw), 0.0)
    w /= w.sum()
    m = w @ theta
    return {"ess": float(1.0 / np.sum(w**2)), "draws": draws, "mean": m,
            "sd": np.sqrt(np.maximum(w @ (theta - m) ** 2, 0.0)), "theta": theta, "weights": w, "cost": cost}


def fit(problem: Problem, settings: dict, costs=None, log=print) -> dict:
    """Global stage, local fits from the ``starts`` best distinct points, Laplace posterior, importance check.

    ``settings``: config ``inference.fit``. Returns the best fit (``z``, ``cost``, ``jac``), every local
    fit, the global sample, ``mean``/``cov`` (parameter units) and the importance check.
    """
    z, cost = global_stage(problem, settings["sobol_points"], settings["box"], settings["seed"], costs)
    log(f"global stage: {len(z)} points, best costs {np.round(np.sort(cost)[:4], 2).tolist()}")
    order = np.argsort(cost)
    starts = []
    for i in order:
        if all(np.max(np.abs(z[i] - z[j])) > 0.5 for j in starts):
            starts.append(i)
        if len(starts) == settings["starts"]:
            break
    fits = []
    for k, i in enumerate(starts, 1):
        f = local_fit(problem, z[i], settings["max_nfev"])
        fits.append({**f, "start": z[i]})
        log(f"local fit {k}/{len(starts)}: cost {cost[i]:.3f} -> {f['cost']:.3f} in {f['nfev']} evaluations, "
            f"theta {np.round(problem.centre + problem.width * f['z'], 4).tolist()}")
    best = min(fits, key=lambda f: f["cost"])
    mean, cov = laplace(problem, best)
    check = importance_check(problem, mean, cov, settings["importance_draws"], settings["seed"] + 1, costs)
    log(f"Laplace: mean {np.round(mean, 4).tolist()}, sd {np.round(np.sqrt(np.diag(cov)), 4).tolist()}; importance "
        f"check: ESS {check['ess']:.1f} of {check['draws']}, mean {np.round(check['mean'], 4).tolist()}, "
        f"sd {np.round(check['sd'], 4).tolist()}")
    return {"best": best, "fits": fits, "sample_z": z, "sample_cost": cost, "mean": mean, "cov": cov,
            "importance": check}


def profile(problem: Problem, best_z: np.ndarray, name: str, span: float, points: int, max_nfev: int,
            sd: float | None = None, log=print) -> list[dict]:
    """The profile of the cost along parameter ``name``: the other parameters re-fitted at each value.

    Values centre + z width for z on [-span, span], the best fit's value and, with the posterior ``sd``
    (parameter units), the best fit +-1, 2 sd (where the Laplace approximation is tested); walked
    outward from the best fit, each local fit warm-started from its neighbour's.
    """
    i = problem.names.index(name)
    low, _ = problem.bounds()
    fine = [] if sd is None else [best_z[i] + k * sd / problem.width[i] for k in (-2, -1, 1, 2)]
    grid = np.concatenate([np.linspace(max(-span, low[i]), span, points), [best_z[i]], fine])
    grid = np.unique(grid[grid >= low[i]])
    out = {}
    for side in (grid[grid >= best_z[i]], grid[grid < best_z[i]][::-1]):
        z = np.array(best_z, float)
        for v in side:
            z[i] = v
            f = local_fit(problem, z, max_nfev, fixed={i: v})
            z = f["z"]
            out[v] = {"z": z.copy(), "cost": f["cost"]}
            log(f"profile {name} = {problem.centre[i] + problem.width[i] * v:.4g}: cost {f['cost']:.3f}")
    return [{"z_value": v, "value": problem.centre[i] + problem.width[i] * v, **out[v]} for v in sorted(out)]


def problem_from_config(cfg: dict, raw: dict, chain: MeasurementChain) -> Problem:
    """The :class:`Problem` of a validated run config, its device mapping and the measurement chain."""
    inf = cfg["inference"]
    setup = Setup(cfg["pulses"], cfg["numerics"], cfg["stroboscopic"], cfg["landscape"])
    names = tuple(p["name"] for p in inf["parameters"])
    centre = supplement_values(raw, names)
    ends = procedure_ends(setup, resolve(raw, cfg["stroboscopic"]["bias_point"]))
    obs = inf["observations"]
    check_held_out([o["name"] for o in obs])
    return Problem(names, np.array([centre[n] for n in names]), np.array([p["width"] for p in inf["parameters"]]),
                   tuple(o["name"] for o in obs), np.array([o["value"] for o in obs], float),
                   np.array([o["sigma"] for o in obs], float), setup, raw, ends, chain,
                   tuple(o["source"] for o in obs))


def pulls(problem: Problem, z: np.ndarray) -> dict[str, float]:
    """(model - value) / sigma of every observation at ``z``: the tension, in units of its uncertainty."""
    return dict(zip(problem.observations, (problem.model(z) - problem.value) / problem.sigma))


def check_config(cfg: dict, configfiles: list[str]) -> None:
    """The inference section's names and cross-references; raise ConfigError naming the file and key."""
    files = [str(f) for f in configfiles]

    def fail(parts: list, message: str):
        raise ConfigError(f"{file_setting(parts, files, files[-1] if files else '<config>')}: key "
                          f"'{key_path(parts)}': {message}")

    inf = cfg["inference"]
    for key in ("parameters", "observations"):
        if not inf[key]:
            fail(["inference", key], "is empty; allowed: at least one entry (or inference.enabled: false)")
    seen = set()
    for i, p in enumerate(inf["parameters"]):
        if p["name"] not in PARAMETERS:
            fail(["inference", "parameters", i, "name"], f"unknown parameter '{p['name']}'; allowed: "
                 f"{sorted(set(PARAMETERS) - set(EXTENSION_PARAMETERS))}")
        if p["name"] in EXTENSION_PARAMETERS:  # a known parameter, but the model comparison's
            fail(["inference", "parameters", i, "name"], f"'{p['name']}' is a device extension's: the model "
                 "comparison fits it (inference.model_comparison.variants); allowed: "
                 f"{sorted(set(PARAMETERS) - set(EXTENSION_PARAMETERS))}")
        if p["name"] in seen:
            fail(["inference", "parameters", i, "name"], f"'{p['name']}' is listed twice; allowed: once")
        seen.add(p["name"])
    seen = set()
    for i, o in enumerate(inf["observations"]):
        if o["name"].startswith(HELD_OUT_PREFIXES):
            fail(["inference", "observations", i, "name"], f"'{o['name']}' is a held-out quantity (RB, QPT): the "
                 f"calibrated model predicts it and never fits it; allowed: {sorted(OBSERVABLES)}")
        if o["name"] not in OBSERVABLES:
            fail(["inference", "observations", i, "name"], f"unknown observable '{o['name']}'; allowed: "
                 f"{sorted(OBSERVABLES)}")
        if o["name"] in seen:
            fail(["inference", "observations", i, "name"], f"'{o['name']}' is listed twice; allowed: once")
        seen.add(o["name"])
    names = [p["name"] for p in inf["parameters"]]
    if inf["profile"]["parameter"] not in names:
        fail(["inference", "profile", "parameter"], f"'{inf['profile']['parameter']}' is not fitted; allowed: {names}")
    pred, rb, qpt = inf["predictive"], cfg["rb"], cfg["qpt"]
    tg = float(pred["tg_ns"])
    if tg not in [float(t) for t in rb["gate_times_ns"]] or tg not in [float(t) for t in qpt["gate_times_ns"]]:
        fail(["inference", "predictive", "tg_ns"], f"{pred['tg_ns']} must be one of rb.gate_times_ns and of "
             "qpt.gate_times_ns (the predictions stand beside those stages' results)")
    if tg != float(cfg["readout"]["tg_ns"]):
        fail(["inference", "predictive", "tg_ns"], f"must equal readout.tg_ns = {cfg['readout']['tg_ns']} "
             "(tomography's 1-2 pre-rotations come from the readout stage)")
    if "paper" not in rb["wahwah_parameters"]:
        fail(["inference", "enabled"], "the held-out numbers use Table S3's Wah-Wah pulses: rb.wahwah_parameters "
             "must contain 'paper' (or set inference.enabled: false)")
    limits = (("rb_sequences", rb["trains"] * rb["randomisations"], "rb.trains x rb.randomisations"),
              ("standard_tb_points", rb["standard"]["points"], "rb.standard.points"),
              ("qpt_sequences", qpt["trains"] * qpt["randomisations"], "qpt.trains x qpt.randomisations"))
    for key, limit, what in limits:
        if pred[key] > limit:
            fail(["inference", "predictive", key], f"{pred[key]} exceeds {what} = {limit}")
    if rb["extrapolation_points"] < 2 or rb["standard"]["points"] < 2:
        fail(["rb", "standard", "points"], "the predictions' EPS(t_s) intercept needs at least two step times")


def chain_from_tables(device, readout: pd.DataFrame, gates: pd.DataFrame, pulses12: pd.DataFrame, tg_ns: float,
                      numerics: dict) -> MeasurementChain:
    """The measurement chain from the readout stage's tables (true and calibrated beta, Q_b's pi pulses at ``tg_ns``)."""
    rows = {"01": select_gate(gates, tg_ns=float(tg_ns), target="qb", envelope="drag", theta="pi",
                              parameters="calibrated"),
            "12": select_gate(pulses12, tg_ns=float(tg_ns), target="qb", theta="pi")}
    beta = {col: {k: model_from_table(readout, k, col).beta for k in ("qa", "qb")}
            for col in ("beta_true", "beta_calibrated")}
    return MeasurementChain(beta["beta_true"], beta["beta_calibrated"], prerotation_maps(device, rows, numerics))


def summary(problem: Problem, result: dict) -> dict:
    """JSON-ready posterior: priors, Laplace mean/sd/correlations, importance check, fits, pulls, model values."""
    mean, cov = result["mean"], result["cov"]
    sd = np.sqrt(np.diag(cov))
    imp = result["importance"]
    z_mean = (mean - problem.centre) / problem.width
    at_centre, at_mean = problem.predict(problem.theta(np.zeros(len(problem.names)))), problem.predict(problem.theta(z_mean))
    chi2 = float(np.sum(((np.array([at_mean[n] for n in problem.observations]) - problem.value) / problem.sigma) ** 2))
    return {
        "parameters": list(problem.names), "unit": [PARAMETERS[n].unit for n in problem.names],
        "prior_centre": problem.centre.tolist(), "prior_width": problem.width.tolist(),
        "posterior_mean": mean.tolist(), "posterior_sd": sd.tolist(), "covariance": cov.tolist(),
        "correlation": (cov / np.outer(sd, sd)).tolist(),
        "importance": {"ess": imp["ess"], "draws": imp["draws"], "mean": imp["mean"].tolist(), "sd": imp["sd"].tolist()},
        "best_cost": result["best"]["cost"], "chi2_observations": chi2, "n_observations": len(problem.observations),
        "fits": [{"start_z": f["start"].tolist(), "z": f["z"].tolist(), "cost": f["cost"], "nfev": int(f["nfev"])}
                 for f in result["fits"]],
        "observations": [{"name": n, "value": float(v), "sigma": float(s), "source": src, "supplement": at_centre[n],
                          "calibrated": at_mean[n], "pull_supplement": (at_centre[n] - v) / s,
                          "pull_calibrated": (at_mean[n] - v) / s}
                         for n, v, s, src in zip(problem.observations, problem.value, problem.sigma,
                                                 problem.sources or [""] * len(problem.observations))],
        "observables": {"supplement": at_centre, "calibrated": at_mean},
    }


def observable_spread(problem: Problem, result: dict, draws: int, seed: int) -> dict:
    """Observables at posterior draws (68 % intervals of the train rows) and at centre +- 1 prior width of each
    parameter (the sensitivity chart): {"draws": [values...], "sensitivity": {name: {"plus": .., "minus": ..}}}."""
    rng = np.random.default_rng(seed)
    theta = rng.multivariate_normal(result["mean"], result["cov"], size=draws)
    low, _ = problem.bounds()
    z = np.maximum((theta - problem.centre) / problem.width, low)
    out = {"draws": [problem.predict(problem.theta(x)) for x in z], "sensitivity": {}}
    for j, name in enumerate(problem.names):
        side = {}
        for sign, tag in ((1.0, "plus"), (-1.0, "minus")):
            x = np.zeros(len(problem.names))
            x[j] = max(sign, low[j])
            side[tag] = problem.predict(problem.theta(x))
        out["sensitivity"][name] = side
    return out
