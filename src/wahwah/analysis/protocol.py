"""The sampling distribution of the paper's RB estimator (issue 19, §2): fits of repeated virtual experiments.

Each repeat's mean decay is fitted as the stage fits its data (``analysis.rb.bootstrap``: the
paper's forms, weights from the SEM over sequences, 95 % percentile intervals from a bootstrap
over sequences). Per repeat and model: eps, A, alpha, gamma, the interval, ``converged`` (finite
estimates), ``A_at_bound`` (A within 1e-4 of a bound: 1/3 or 1/2 in the leakage form, 0 or 1 in the
standard one) and ``roles_exchanged`` (leakage form: the fitted alpha lies nearer, in log, to the
exact leakage rate gamma_exact than to the exact depolarising alpha_exact: the fast term took the
leakage decay). The summary puts each distribution beside the paper's value (its percentile) and
beside §1's exact eps (bias, coverage of the intervals).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.rb import MODELS, bootstrap

BOUND_TOL = 1e-4


def fit_repeats(n: np.ndarray, f: np.ndarray, models: list[str], resamples: int, seed: int,
                exact: dict | None = None) -> pd.DataFrame:
    """One row per repeat and model of the fidelities ``f`` (repeats, S, m) at data points ``n``.

    ``exact``: §1's alpha_exact and gamma_exact of the case (for ``roles_exchanged``), or None.
    """
    rows = []
    for r, f_rep in enumerate(f):
        for model in models:
            b = bootstrap(n, f_rep, model, resamples, seed + r)
            fit, m = b["fit"], MODELS[model]
            lo, hi = m.lower[-1], m.upper[-1]
            row = {"repeat": r, "model": model, "eps": b["eps"], "eps_ci_low": b["eps_ci_low"],
                   "eps_ci_high": b["eps_ci_high"], "A": b["A"], "alpha": fit["alpha"], "gamma": fit["gamma"],
                   "converged": bool(np.isfinite([b["eps"], b["A"], fit["chi2"]]).all()),
                   "A_at_bound": bool(min(abs(b["A"] - lo), abs(b["A"] - hi)) < BOUND_TOL)}
            swapped = False
            if exact and np.isfinite(fit["gamma"]) and exact.get("gamma_exact", 0) > 0:
                log_a = np.log(max(fit["alpha"], 1e-300))
                swapped = abs(log_a - np.log(exact["gamma_exact"])) < abs(log_a - np.log(exact["alpha_exact"]))
            row["roles_exchanged"] = bool(swapped)
            rows.append(row)
    return pd.DataFrame(rows)


def percentile_of(values: np.ndarray, x: float) -> float:
    """Percentile (0-100) at which ``x`` falls in ``values``: the fraction below it, ties counted half."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(100 * ((v < x).sum() + 0.5 * (v == x).sum()) / len(v)) if len(v) else np.nan


def summarise(dist: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Per case (``keys``) and model: the EPS and A distribution, the paper's percentile, bias and coverage.

    ``dist`` needs, besides ``keys``: model, eps, eps_ci_low, eps_ci_high, A, converged, A_at_bound,
    roles_exchanged, paper_eps, eps_exact, paper_estimator.
    """
    rows = []
    for key, d in dist.groupby(keys + ["model"], sort=False):
        ok = d[d.converged]
        eps = ok.eps.to_numpy()
        paper, exact = float(d.paper_eps.iloc[0]), float(d.eps_exact.iloc[0])
        q = np.quantile(eps, [0.025, 0.16, 0.5, 0.84, 0.975]) if len(eps) else [np.nan] * 5
        pct = percentile_of(eps, paper)
        rows.append({**dict(zip(keys + ["model"], key)), "paper_estimator": d.model.iloc[0] == d.paper_estimator.iloc[0],
                     "repeats": len(d), "converged_fraction": len(ok) / len(d), "eps_mean": eps.mean(),
                     "eps_sd": eps.std(ddof=1) if len(eps) > 1 else np.nan, "eps_q025": q[0], "eps_q16": q[1],
                     "eps_median": q[2], "eps_q84": q[3], "eps_q975": q[4], "A_mean": ok.A.mean(),
                     "A_q025": ok.A.quantile(0.025), "A_q975": ok.A.quantile(0.975), "eps_exact": exact,
                     "bias": eps.mean() - exact, "relative_bias": eps.mean() / exact - 1,
                     "coverage": float(((ok.eps_ci_low <= exact) & (exact <= ok.eps_ci_high)).mean()),
                     "A_at_bound_fraction": float(d.A_at_bound.mean()),
                     "roles_exchanged_fraction": float(d.roles_exchanged.mean()),
                     "paper_eps": paper, "sampling_percentile": pct,
                     "paper_inside_central_95": bool(2.5 <= pct <= 97.5)})
    return pd.DataFrame(rows)
