"""RB tables: EPS(t_s) straight-line extrapolation of each case, and the rows of one case."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.special import ndtri, stdtrit  # the normal and Student-t quantiles (scipy.stats costs 0.6 s to import)


def linear_extrapolation(ts_ns, eps, eps_ci_low, eps_ci_high, first: int = 10, level: float = 0.95,
                         ci_level: float = 0.95) -> dict:
    """Weighted straight line EPS = intercept + slope t_s through the ``first`` shortest steps t_s (ns).

    sigma of each EPS: its ``ci_level`` interval width / (2 z) (z = 1.96 for 95 %). The parameter
    covariance is scaled by the reduced chi2 where that exceeds 1; the intercept interval uses the
    Student-t quantile with n - 2 degrees of freedom at ``level``.
    """
    order = np.argsort(np.asarray(ts_ns, float))[:first]
    t, y, lo, hi = (np.asarray(a, float)[order] for a in (ts_ns, eps, eps_ci_low, eps_ci_high))
    if t.size < 3:
        raise ValueError("the extrapolation needs at least three points")
    sigma = np.maximum((hi - lo) / (2 * ndtri((1 + ci_level) / 2)), 1e-15)
    x = np.stack([np.ones_like(t), t], axis=-1) / sigma[:, None]
    cov = np.linalg.inv(x.T @ x)
    coef = cov @ x.T @ (y / sigma)
    red_chi2 = float(((x @ coef - y / sigma) ** 2).sum() / (t.size - 2))
    half = stdtrit(t.size - 2, (1 + level) / 2) * np.sqrt(cov[0, 0] * max(red_chi2, 1.0))
    return {"slope_per_ns": float(coef[1]), "intercept": float(coef[0]), "intercept_ci_low": float(coef[0] - half),
            "intercept_ci_high": float(coef[0] + half), "reduced_chi2": red_chi2, "n_points": int(t.size)}



CASE_COLUMNS = ["target", "mode", "target_envelope", "target_parameters", "other_envelope", "other_parameters",
                "pauli_set", "tg_ns"]


def extrapolations(selected: pd.DataFrame, first: int = 10) -> pd.DataFrame:
    """:func:`linear_extrapolation` of each case's EPS(t_s) (rows of rb_eps.csv, one per t_s), with its keys."""
    rows = []
    for keys, grp in selected.groupby(CASE_COLUMNS, sort=False):
        if len(grp) < 3:
            continue
        fit = linear_extrapolation(grp.ts_ns, grp.eps, grp.eps_ci_low, grp.eps_ci_high, first)
        rows.append({**dict(zip(CASE_COLUMNS, keys)), "models": "+".join(sorted(grp.model.unique())), **fit})
    return pd.DataFrame(rows)


def select_case(frame: pd.DataFrame, target: str, mode: str, target_envelope: str, other_envelope: str,
                target_parameters: str | None = None, other_parameters: str | None = None) -> pd.DataFrame:
    """Rows of an RB table (rb_eps, decays, extrapolation, budget) of one case; parameters None: any."""
    sel = frame[(frame.target == target) & (frame["mode"] == mode) & (frame.target_envelope == target_envelope)
                & (frame.other_envelope == other_envelope)]
    if target_parameters:
        sel = sel[sel.target_parameters == target_parameters]
    if other_parameters:
        sel = sel[sel.other_parameters == other_parameters]
    return sel.sort_values("ts_ns") if "ts_ns" in sel else sel
