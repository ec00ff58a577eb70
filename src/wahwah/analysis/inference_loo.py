"""Which training data pin which parameter (issue 20 §1): leave one group out, model discrepancy, the default's rule.

* :data:`GROUPS` is the one table mapping training observations to groups (by name prefix; every
  observable of :data:`wahwah.experiments.observables.OBSERVABLES` belongs to exactly one).
* Leave one group out: :func:`drop_group` is the inference :class:`~wahwah.analysis.inference.Problem`
  without that group's observations, refitted by :func:`refit` (the stage's own global + local fit,
  plus a warm start at the all-data optimum, Laplace posterior, importance check).
* Model discrepancy (Kennedy & O'Hagan in spirit): :class:`Inflated` scales every sigma of group g by
  s_g = exp(u_g), with a half-normal prior on u_g = log s_g (scale ``tau``, u_g >= 0: inflation only),
  fitted jointly with the couplings. Per group the negative log posterior gains
  n_g u_g + u_g^2 / (2 tau^2) = (u_g + n_g tau^2)^2 / (2 tau^2) + const, so it stays a sum of squares:
  residuals r_i exp(-u_g) and (z_g + n_g tau) with z_g = u_g / tau >= 0.
* The default `calibrated` model is chosen by :func:`choose_default`, which sees training-side numbers
  only (the negative log posterior on every training observation at the quoted sigmas).
Held-out quantities (RB, QPT) never enter any of these fits or the choice.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from wahwah.analysis.inference import Problem, check_held_out, fit, importance_check, laplace, local_fit

# group key -> (name as issue 20 gives it, observation-name prefixes). The one place observations get a group.
GROUPS: dict[str, tuple[str, tuple[str, ...]]] = {
    "fig2": ("Fig. 2", ("fig2_",)),
    "figS2": ("Fig. S2", ("figS2_",)),
    "figS3": ("Fig. S3 and Table S3's notches at bias point 1", ("figS3_",)),
    "bias23": ("bias points 2-3", ("bias2_", "bias3_")),
    "phase_qb": ("Q_b phases", ("phase_qb_",)),
    "phase_qa": ("Q_a phases", ("phase_qa_",)),
    "beta": ("Table S3's DRAG beta", ("beta_",)),
}
REFERENCE, DISCREPANCY = "all", "discrepancy"  # variant names beside drop_<group>


def group_of(name: str) -> str:
    """The group of observation ``name``; ValueError unless exactly one group claims it."""
    hits = [g for g, (_, prefixes) in GROUPS.items() if name.startswith(prefixes)]
    if len(hits) != 1:
        raise ValueError(f"observation {name!r} belongs to {len(hits)} groups {hits}; allowed: exactly one")
    return hits[0]


def variants(groups, discrepancy: bool) -> list[str]:
    """Variant names: the reference fit, one per dropped group, then the discrepancy model."""
    return [REFERENCE] + [f"drop_{g}" for g in groups] + ([DISCREPANCY] if discrepancy else [])


def dropped_group(variant: str) -> str:
    """The group a variant leaves out ('' for the reference and the discrepancy model)."""
    return variant[len("drop_"):] if variant.startswith("drop_") else ""


def drop_group(problem: Problem, group: str) -> Problem:
    """``problem`` without the observations of ``group`` (raise if it has none: nothing would be dropped)."""
    keep = [i for i, n in enumerate(problem.observations) if group_of(n) != group]
    if len(keep) == len(problem.observations):
        raise ValueError(f"no observation of group {group!r} in the problem")
    sources = tuple(problem.sources[i] for i in keep) if problem.sources else ()
    out = dataclasses.replace(problem, observations=tuple(problem.observations[i] for i in keep),
                              value=problem.value[keep], sigma=problem.sigma[keep], sources=sources)
    check_held_out(out.observations)
    return out


class Inflated:
    """``problem`` with one variance-inflation factor s_g = exp(u_g) per group (see the module docstring).

    Parameters: the couplings, then ``log_inflation_<group>`` (centre 0, width ``tau``, z >= 0); ``group_by``
    maps an observation name to its group (default :func:`group_of`, the paper's groups). Duck-types
    the :class:`Problem` interface :func:`fit`, :func:`local_fit`, :func:`laplace` and
    :func:`importance_check` use.
    """

    def __init__(self, problem: Problem, tau: float, group_by=group_of):
        self.base, self.tau = problem, float(tau)
        self.groups = tuple(dict.fromkeys(group_by(n) for n in problem.observations))
        self.index = np.array([self.groups.index(group_by(n)) for n in problem.observations])
        self.counts = np.bincount(self.index, minlength=len(self.groups)).astype(float)
        p = len(problem.names)
        self.p = p
        self.names = tuple(problem.names) + tuple(f"log_inflation_{g}" for g in self.groups)
        self.centre = np.concatenate([problem.centre, np.zeros(len(self.groups))])
        self.width = np.concatenate([problem.width, np.full(len(self.groups), self.tau)])

    def split(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        z = np.asarray(z, float)
        return z[: self.p], z[self.p:]

    def theta(self, z: np.ndarray) -> dict[str, float]:
        return self.base.theta(self.split(z)[0])

    def residuals(self, z: np.ndarray) -> np.ndarray:
        zt, zu = self.split(z)
        r = (self.base.model(zt) - self.base.value) / self.base.sigma
        return np.concatenate([r * np.exp(-self.tau * zu[self.index]), zt, zu + self.counts * self.tau])

    def cost(self, z: np.ndarray) -> float:
        return 0.5 * float(np.sum(self.residuals(z) ** 2))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        low, high = self.base.bounds()
        return np.concatenate([low, np.zeros(len(self.groups))]), np.concatenate([high, np.full(len(self.groups),
                                                                                             np.inf)])


def refit(problem, settings: dict, warm_z: np.ndarray | None, costs=None, log=print, global_stage: bool = True,
          importance: bool = True) -> dict:
    """The inference fit of ``problem`` (``settings``: config ``inference.fit``): the stage's global + local
    fit (if ``global_stage``) and a local fit warm-started at ``warm_z``; the best optimum's Laplace
    posterior and (if ``importance``) its importance check (the keys of :func:`fit`'s result; without the
    check ``importance`` holds ESS nan)."""
    fits, result = [], None
    if global_stage:
        result = fit(problem, settings, costs, log)
        fits = result["fits"]
    if warm_z is not None:
        warm = local_fit(problem, warm_z, settings["max_nfev"])
        log(f"warm start: cost {problem.cost(np.asarray(warm_z, float)):.3f} -> {warm['cost']:.3f} "
            f"in {warm['nfev']} evaluations")
        fits = fits + [{**warm, "start": np.asarray(warm_z, float)}]
    best = min(fits, key=lambda f: f["cost"])
    if result is not None and best is result["best"]:
        return result
    mean, cov = laplace(problem, best)
    check = importance_check(problem, mean, cov, settings["importance_draws"], settings["seed"] + 1, costs) \
        if importance else {"ess": float("nan")}
    return {**(result or {}), "best": best, "fits": fits, "mean": mean, "cov": cov, "importance": check}


def forward_jacobian(problem, z: np.ndarray, step: float = 1e-4) -> np.ndarray:
    """Jacobian of ``problem.residuals`` at ``z`` by forward differences (valid on a lower bound)."""
    z = np.asarray(z, float)
    r0 = problem.residuals(z)
    return np.stack([(problem.residuals(z + step * e) - r0) / step for e in np.eye(len(z))], axis=1)


def chi2(problem: Problem, values: dict[str, float], names) -> float:
    """Sum of squared pulls of observations ``names`` of ``problem`` given model ``values`` (nominal sigmas)."""
    index = [problem.observations.index(n) for n in names]
    model = np.array([values[n] for n in names])
    return float(np.sum(((model - problem.value[index]) / problem.sigma[index]) ** 2))


def training_cost(problem: Problem, values: dict[str, float], z: np.ndarray) -> float:
    """Negative log posterior of the full training ``problem`` (every group, quoted sigmas) at ``z`` whose
    model ``values`` are given: 0.5 (chi2 + |z|^2). The quantity :func:`choose_default` compares."""
    return 0.5 * (chi2(problem, values, problem.observations) + float(np.sum(np.asarray(z, float) ** 2)))


CHOICE_COLUMNS = ("variant", "training_cost")


def choose_default(training: pd.DataFrame, tolerance: float = 1e-3) -> str:
    """The variant whose posterior mean becomes the `calibrated` model (docs/modelling/inference_loo.md).

    ``training``: the columns :data:`CHOICE_COLUMNS` only (training-side numbers; anything else is
    refused). Rule: the reference fit ('all'), unless another variant's posterior mean has a training cost
    lower by more than ``tolerance`` (then the reference fit missed that optimum, and the lowest wins).
    """
    extra = [c for c in training.columns if c not in CHOICE_COLUMNS]
    if extra:
        raise ValueError(f"the choice of the default model reads training-side columns only; got {extra}")
    cost = dict(zip(training.variant, training.training_cost))
    best = min(cost, key=cost.get)
    return best if cost[best] < cost[REFERENCE] - tolerance else REFERENCE


def draw_members(names, mean: np.ndarray, cov: np.ndarray, units, draws: int, seed: int) -> list[dict]:
    """Posterior mean then ``draws`` Laplace draws of the couplings (``units`` '1': kept positive), as members."""
    theta = lambda v: dict(zip(names, map(float, v)))  # noqa: E731
    rng = np.random.default_rng(seed)
    sample = rng.multivariate_normal(np.asarray(mean, float), np.asarray(cov, float), size=draws)
    positive = np.array([u == "1" for u in units])
    sample[:, positive] = np.abs(sample[:, positive])
    return [{"name": "posterior_mean", "theta": theta(mean)}] + [
        {"name": f"draw_{k}", "theta": theta(d)} for k, d in enumerate(sample, 1)]



def fit_variant(full: Problem, variant: str, settings: dict, tau: float, warm_z: np.ndarray | None, costs=None,
                log=print, reference: dict | None = None, group_by=group_of) -> dict:
    """One variant's posterior and the training-side numbers of the table (JSON-ready).

    ``full``: the problem of every training observation; ``settings``: config ``inference.fit``; ``tau``:
    the discrepancy prior's scale; ``warm_z``: the all-data optimum (z). ``reference``: the inference
    stage's posterior (``posterior.json``), used as the 'all' variant instead of fitting again. ``group_by``:
    observation name -> group of the discrepancy factors and ``chi2_by_group`` (default: the paper's groups).
    Returns the couplings' mean, sd and covariance, the fitted observations, each group's chi2 at the
    posterior mean (nominal sigmas; the dropped group's is a prediction), the training cost
    (:func:`training_cost`), and, for the discrepancy model, each group's MAP inflation and its log sd.
    """
    group = dropped_group(variant)
    p = len(full.names)
    inflation = {}
    if variant == REFERENCE and reference is not None:
        mean, cov = np.asarray(reference["posterior_mean"], float), np.asarray(reference["covariance"], float)
        observations, ess = full.observations, reference["importance"]["ess"]
    else:
        if variant == DISCREPANCY:
            problem = Inflated(full, tau, group_by)
            start = None if warm_z is None else np.concatenate([warm_z, np.full(len(problem.groups), 0.1)])
            # no importance check: the log inflations sit on their bound (0), where the Gaussian is cut
            res = refit(problem, settings, start, costs, log, global_stage=warm_z is None, importance=False)
            # the least-squares Jacobian drops the columns of parameters on a bound: recompute it one-sided
            res["mean"], res["cov"] = laplace(problem, {**res["best"], "jac": forward_jacobian(problem, res["best"]["z"])})
            sd_u = np.sqrt(np.diag(res["cov"]))[p:]
            inflation = {g: {"s": float(np.exp(res["mean"][p + k])), "log_s": float(res["mean"][p + k]),
                             "log_s_sd": float(sd_u[k])} for k, g in enumerate(problem.groups)}
            observations = full.observations
        else:
            problem = drop_group(full, group) if group else full
            res = refit(problem, settings, warm_z, costs, log)
            observations = problem.observations
        mean, cov, ess = res["mean"][:p], res["cov"][:p, :p], res["importance"]["ess"]
    check_held_out(observations)
    z = (mean - full.centre) / full.width
    values = full.predict(full.theta(z))
    by_group = {}
    for n in full.observations:
        by_group.setdefault(group_by(n), []).append(n)
    chi2_group = {g: chi2(full, values, names) for g, names in by_group.items()}
    fitted = [n for n in full.observations if n in observations]
    return {"variant": variant, "dropped": group, "dropped_label": GROUPS[group][0] if group else "",
            "observations": list(observations), "parameters": list(full.names), "mean": mean.tolist(),
            "sd": np.sqrt(np.diag(cov)).tolist(), "covariance": cov.tolist(), "importance_ess": float(ess),
            "chi2_fitted": chi2(full, values, fitted), "n_fitted": len(fitted),
            "chi2_dropped": chi2_group.get(group, float("nan")) if group else float("nan"),
            "n_dropped": len(by_group.get(group, [])) if group else 0, "chi2_by_group": chi2_group,
            "training_cost": training_cost(full, values, z), "inflation": inflation, "model_values": values}


# Held-out numbers reported per variant (names of analysis.predictions.HELD_OUT)
QUANTITIES = ("rb_qb_alt_drag_eps", "rb_qb_alt_wahwah_eps", "rb_qb_alt_drag_A", "rb_qb_baseline_eps",
              "rb_qa_baseline_eps", "qpt_drag_shortfall", "qpt_wahwah_max_diff")


def loo_table(fits: list[dict], predictive: pd.DataFrame) -> pd.DataFrame:
    """``results/tables/inference_loo.csv``: one row per variant.

    Columns: variant, dropped group (key and name), the default-model choice (from the training cost
    only, decided before any held-out column is read), importance ESS, chi2 of the fitted observations
    and of the dropped group (a prediction), the training cost, each parameter's mean and sd, each
    group's inflation (discrepancy), then each :data:`QUANTITIES` value at the posterior mean with the
    68 % interval of (draw - mean) around it (reduced counts, common sequences).
    """
    from wahwah.analysis.predictions import _interval  # the inference stage's interval rule

    training = pd.DataFrame([{"variant": f["variant"], "training_cost": f["training_cost"]} for f in fits])
    chosen = choose_default(training)
    rows = []
    for f in fits:
        row = {"variant": f["variant"], "dropped_group": f["dropped"], "dropped_label": f["dropped_label"],
               "chosen_default": f["variant"] == chosen, "importance_ess": f["importance_ess"],
               "n_fitted": f["n_fitted"], "chi2_fitted": f["chi2_fitted"], "n_dropped": f["n_dropped"],
               "chi2_dropped": f["chi2_dropped"], "training_cost": f["training_cost"]}
        for n, m, s in zip(f["parameters"], f["mean"], f["sd"]):
            row[f"mean_{n}"], row[f"sd_{n}"] = m, s
        for g in GROUPS:
            row[f"chi2_{g}"] = f["chi2_by_group"].get(g, float("nan"))
            v = f["inflation"].get(g)
            row[f"inflation_{g}"] = v["s"] if v else float("nan")
            row[f"log_inflation_sd_{g}"] = v["log_s_sd"] if v else float("nan")
        d = predictive[predictive.variant == f["variant"]]
        by = {(m, q): v for m, q, v in d[["member", "quantity", "value"]].itertuples(index=False)}
        draws = sorted(set(d.member) - {"posterior_mean"})
        for q in QUANTITIES:
            centre = by.get(("posterior_mean", q), float("nan"))
            lo, hi = _interval([by.get((m, q), float("nan")) for m in draws], centre, centre)
            row[q], row[f"{q}_ci68_low"], row[f"{q}_ci68_high"] = centre, lo, hi
        rows.append(row)
    return pd.DataFrame(rows)


def profile_valleys(values, costs) -> list[float]:
    """Values of a profile's local minima other than its lowest point (interior points below both neighbours)."""
    order = np.argsort(values)
    v, c = np.asarray(values, float)[order], np.asarray(costs, float)[order]
    low = int(np.argmin(c))
    return [float(v[k]) for k in range(1, len(v) - 1) if c[k] < c[k - 1] and c[k] < c[k + 1] and k != low]


def check_config(cfg: dict, configfiles: list[str]) -> None:
    """``inference.loo``'s cross-references (the schema checks names and types); raise ConfigError naming file
    and key: a dropped group needs observations, and what stays must be fitted; the profile's parameter is
    fitted; the reduced counts fit in the stages' experiments."""
    from wahwah.config.configtools import ConfigError, file_setting, key_path

    files = [str(f) for f in configfiles]

    def fail(parts: list, message: str):
        raise ConfigError(f"{file_setting(parts, files, files[-1] if files else '<config>')}: key "
                          f"'{key_path(parts)}': {message}")

    inf = cfg["inference"]
    loo, names = inf["loo"], [o["name"] for o in inf["observations"]]
    present = sorted({group_of(n) for n in names})
    for i, g in enumerate(loo["groups"]):
        if g not in present:
            fail(["inference", "loo", "groups", i], f"group '{g}' has no observation in inference.observations; "
                 f"allowed: {present}")
        if all(group_of(n) == g for n in names):
            fail(["inference", "loo", "groups", i], f"dropping '{g}' leaves no observation to fit")
    fitted = [p["name"] for p in inf["parameters"]]
    if loo["profile"]["parameter"] not in fitted:
        fail(["inference", "loo", "profile", "parameter"], f"'{loo['profile']['parameter']}' is not fitted; "
             f"allowed: {fitted}")
    pred, rb, qpt = loo["predictive"], cfg["rb"], cfg["qpt"]
    for key, limit, what in (("rb_sequences", rb["trains"] * rb["randomisations"], "rb.trains x rb.randomisations"),
                             ("standard_tb_points", rb["standard"]["points"], "rb.standard.points"),
                             ("qpt_sequences", qpt["trains"] * qpt["randomisations"], "qpt.trains x qpt.randomisations")):
        if pred[key] > limit:
            fail(["inference", "loo", "predictive", key], f"{pred[key]} exceeds {what} = {limit}")
