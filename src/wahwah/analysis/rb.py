"""Randomized-benchmarking decay fits, bootstrap intervals and model choice (supplement, "Randomized benchmarking").

Input of one RB case: the data points N (number of pi/2 pulses) and the fidelity F[s, N] of each of
S sequences (population of the ideal final state, in [0, 1]). The mean decay F(N) over sequences is
fitted with one of ``MODELS``; alpha is its fast decay rate per pi/2 pulse (the leakage models order
their two rates, gamma = ratio alpha <= alpha), the error per computational step is
EPS = (1 - exp(-alpha)) / 2 and A is the asymptote. Every model is linear in its amplitudes once its
rates are fixed, F = offset(N) + design(N) @ amplitudes, which gives the initial guesses (a grid over
the rates with the amplitudes solved by weighted least squares) and half of the Jacobian. Intervals
come from a bootstrap over sequences whose resamples are fitted all at once by a batched, bounded
Levenberg-Marquardt (``fit_batched``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import pandas as pd
from scipy import stats
from scipy.optimize import least_squares

SEM_FLOOR = 1e-6  # smallest sigma of a mean point (zero-noise synthetic data)
AIC_MARGIN = 10.0  # AIC drop the leakage family must achieve to be selected
LEAKAGE_ASYMPTOTE = 0.45  # ... with an asymptote below this (two-level depolarisation gives 1/2)


@dataclass(frozen=True)
class Model:
    """A decay model F(N; theta), theta = (rates..., amplitudes...), F = offset + design @ amplitudes.

    ``terms(n, theta)`` -> offset (..., m), design (..., m, q) from the rates in theta;
    ``rate_jac(n, theta)`` -> dF/d rates (..., m, r); ``grid(n)`` -> rate grid (G, r) for the
    initial guess; ``report(theta)`` -> alpha, gamma, B, C, A (nan where the model has none) of
    F = B exp(-alpha N) + C exp(-gamma N) + A.
    """

    name: str
    formula: str
    params: tuple[str, ...]
    meaning: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    n_rates: int
    terms: Callable
    rate_jac: Callable
    grid: Callable
    report: Callable

    @property
    def k(self) -> int:
        return len(self.params)

    def value(self, n: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """F(N) (..., m) for theta (..., k)."""
        offset, design = self.terms(n, theta)
        return offset + (design @ theta[..., self.n_rates:, None])[..., 0]

    def jac(self, n: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """dF/dtheta (..., m, k)."""
        return np.concatenate([self.rate_jac(n, theta), self.terms(n, theta)[1]], axis=-1)


def _decay(rate: np.ndarray, n: np.ndarray) -> np.ndarray:
    return np.exp(-rate[..., None] * n)


def _rates(n: np.ndarray, count: int = 60) -> np.ndarray:
    """Decay rates whose decay over the data spans 1e-3 ... 300 e-folds."""
    return np.geomspace(1e-3, 300.0, count) / np.max(n)


def _rate_grid(n: np.ndarray) -> np.ndarray:
    """One decay rate (G, 1)."""
    return _rates(n)[:, None]


def _rate_pairs(n: np.ndarray) -> np.ndarray:
    """(alpha, ratio = gamma / alpha) (G, 2) for every gamma <= alpha of a 40-rate grid."""
    a, g = (x.ravel() for x in np.meshgrid(_rates(n, 40), _rates(n, 40), indexing="ij"))
    keep = g <= a
    return np.stack([a[keep], g[keep] / a[keep]], axis=-1)


def _nan(th: np.ndarray) -> np.ndarray:
    return np.full(th.shape[:-1], np.nan)


def _standard_terms(n, th):
    e = _decay(th[..., 0], n)
    return e, (1 - e)[..., None]


def _standard_rate_jac(n, th):
    return (-n * (1 - th[..., 1, None]) * _decay(th[..., 0], n))[..., None]


def _leakage_terms(n, th):
    ea, eg = _decay(th[..., 0], n), _decay(th[..., 0] * th[..., 1], n)
    return 0.5 * ea + 0.5 * eg, (1 - eg)[..., None]


def _leakage_rate_jac(n, th):
    alpha, r, c = th[..., 0, None], th[..., 1, None], 0.5 - th[..., 2, None]
    ea, eg = np.exp(-alpha * n), np.exp(-r * alpha * n)
    return np.stack([-n * (0.5 * ea + r * c * eg), -alpha * n * c * eg], axis=-1)


def _spam_terms(n, th):
    e = _decay(th[..., 0], n)
    return np.zeros_like(e), np.stack([e, np.ones_like(e)], axis=-1)


def _spam_rate_jac(n, th):
    return (-n * th[..., 1, None] * _decay(th[..., 0], n))[..., None]


def _leakage_spam_terms(n, th):
    ea, eg = _decay(th[..., 0], n), _decay(th[..., 0] * th[..., 1], n)
    return np.zeros_like(ea), np.stack([ea, eg, np.ones_like(ea)], axis=-1)


def _leakage_spam_rate_jac(n, th):
    alpha, r, b, c = (th[..., i, None] for i in range(4))
    ea, eg = np.exp(-alpha * n), np.exp(-r * alpha * n)
    return np.stack([-n * (b * ea + r * c * eg), -alpha * n * c * eg], axis=-1)


def _seepage_terms(n, th):
    e = _decay(th[..., 0], n)
    return np.zeros_like(e), np.stack([1 - e, e], axis=-1)


def _seepage_rate_jac(n, th):
    return (-n * (th[..., 2, None] - th[..., 1, None]) * _decay(th[..., 0], n))[..., None]


_ALPHA = "decay rate per pi/2 pulse"
_RATIO = "gamma / alpha in [0, 1] (gamma: the slow leakage decay rate)"
MODELS: dict[str, Model] = {m.name: m for m in (
    Model("standard", "(1 - A) exp(-alpha N) + A", ("alpha", "A"), (_ALPHA, "asymptote (F(0) = 1 forced)"),
          (0.0, 0.0), (np.inf, 1.0), 1, _standard_terms, _standard_rate_jac, _rate_grid,
          lambda th: {"alpha": th[..., 0], "gamma": _nan(th), "B": 1 - th[..., 1], "C": _nan(th), "A": th[..., 1]}),
    Model("leakage", "1/2 exp(-alpha N) + (1/2 - A) exp(-gamma N) + A, gamma = ratio alpha",
          ("alpha", "ratio", "A"), (_ALPHA, _RATIO, "asymptote (1/3: full mixing with the third level)"),
          (0.0, 0.0, 1 / 3), (np.inf, 1.0, 0.5), 2, _leakage_terms, _leakage_rate_jac, _rate_pairs,
          lambda th: {"alpha": th[..., 0], "gamma": th[..., 0] * th[..., 1], "B": np.full_like(th[..., 0], 0.5),
                      "C": 0.5 - th[..., 2], "A": th[..., 2]}),
    Model("standard_spam", "B exp(-alpha N) + A", ("alpha", "B", "A"),
          (_ALPHA, "amplitude (absorbs SPAM)", "asymptote"),
          (0.0, 0.0, 0.0), (np.inf, 1.0, 1.0), 1, _spam_terms, _spam_rate_jac, _rate_grid,
          lambda th: {"alpha": th[..., 0], "gamma": _nan(th), "B": th[..., 1], "C": _nan(th), "A": th[..., 2]}),
    Model("leakage_spam", "B exp(-alpha N) + C exp(-gamma N) + A, gamma = ratio alpha",
          ("alpha", "ratio", "B", "C", "A"), (_ALPHA, _RATIO, "fast amplitude", "slow amplitude", "asymptote"),
          (0.0, 0.0, 0.0, 0.0, 0.0), (np.inf, 1.0, 1.0, 1.0, 1.0), 2, _leakage_spam_terms, _leakage_spam_rate_jac,
          _rate_pairs,
          lambda th: {"alpha": th[..., 0], "gamma": th[..., 0] * th[..., 1], "B": th[..., 2], "C": th[..., 3],
                      "A": th[..., 4]}),
)}

# Leaked population of the two-state (computational / leaked) Markov chain, lambda = exp(-rate) = 1 - L - S.
_SEEPAGE = Model("seepage", "p_inf (1 - lambda^N) + p0 lambda^N", ("rate", "p_inf", "p0"),
                 ("-log lambda per step", "stationary leaked population", "leaked population at N = 0"),
                 (0.0, 0.0, 0.0), (np.inf, 1.0, 1.0), 1, _seepage_terms, _seepage_rate_jac, _rate_grid,
                 lambda th: {})


def eps_of(alpha):
    """Error per computational step EPS = (1 - exp(-alpha)) / 2."""
    return 0.5 * (1 - np.exp(-np.asarray(alpha)))


def sem(f_seq: np.ndarray, floor: float = SEM_FLOOR) -> np.ndarray:
    """Standard error of the mean over sequences (axis -2 of (..., S, m)) of each point, floored at ``floor``."""
    f_seq = np.asarray(f_seq, float)
    return np.maximum(f_seq.std(axis=-2, ddof=1) / np.sqrt(f_seq.shape[-2]), floor)


def _model(model: str | Model) -> Model:
    return MODELS[model] if isinstance(model, str) else model


def _weights(sigma, m: int) -> np.ndarray:
    return np.ones(m) if sigma is None else 1.0 / np.asarray(sigma, float)


def initial_guesses(n: np.ndarray, f: np.ndarray, model: str | Model, sigma=None, starts: int = 3) -> np.ndarray:
    """Up to ``starts`` thetas (starts, k) from the rate grid, amplitudes by weighted least squares (clipped).

    The best grid point first, then the next best whose rates differ from every one taken by more
    than a factor e (one start per basin, e.g. both orderings of two rates).
    """
    m, n, f = _model(model), np.asarray(n, float), np.asarray(f, float)
    w = _weights(sigma, n.size)
    rates = m.grid(n)
    theta = np.concatenate([rates, np.zeros((len(rates), m.k - m.n_rates))], axis=-1)
    offset, design = m.terms(n, theta)
    amp = (np.linalg.pinv(design * w[:, None]) @ ((f - offset) * w)[..., None])[..., 0]
    theta[:, m.n_rates:] = np.clip(amp, m.lower[m.n_rates:], m.upper[m.n_rates:])
    cost = (((m.value(n, theta) - f) * w) ** 2).sum(-1)
    log_rates = np.log(np.maximum(rates, 1e-300))
    taken: list[int] = []
    for i in np.argsort(cost):
        if all(np.abs(log_rates[i] - log_rates[j]).max() > 1.0 for j in taken):
            taken.append(i)
            if len(taken) == starts:
                break
    return theta[taken]


def _least_squares(n: np.ndarray, f: np.ndarray, m: Model, sigma) -> np.ndarray:
    """Bounded weighted least squares: every start refined at once (``fit_batched``), the best of them
    polished by scipy's trust-region reflective method (analytic Jacobian)."""
    w = _weights(sigma, n.size)
    starts = initial_guesses(n, f, m, sigma)
    refined = fit_batched(n, np.tile(f, (len(starts), 1)), m, starts, sigma, iterations=40)
    cost = (((m.value(n, refined) - f) * w) ** 2).sum(-1)
    sol = least_squares(lambda th: (m.value(n, th) - f) * w, refined[np.argmin(cost)],
                        jac=lambda th: m.jac(n, th) * w[:, None], bounds=(m.lower, m.upper), method="trf",
                        x_scale="jac", ftol=1e-12, xtol=1e-12, gtol=1e-12, max_nfev=300)
    return sol.x


def fit_decay(n: np.ndarray, f_mean: np.ndarray, model: str | Model, sigma=None) -> dict:
    """Weighted least-squares fit of the mean decay F(N) (sigma: per-point standard errors, or None).

    Returns the fitted parameters by name, the reported alpha, gamma, B, C, A, ``eps``, ``theta``
    (fitted vector), ``chi2`` (sum of squared weighted residuals; plain RSS when sigma is None),
    ``n_params`` and ``aic``: with sigma, the Gaussian AIC with known errors chi2 + 2k; without,
    m log(RSS / m) + 2k (RSS floored at 1e-300).
    """
    m, n, f = _model(model), np.asarray(n, float), np.asarray(f_mean, float)
    theta = _least_squares(n, f, m, sigma)
    chi2 = float((((m.value(n, theta) - f) * _weights(sigma, n.size)) ** 2).sum())
    aic = chi2 + 2 * m.k if sigma is not None else n.size * np.log(max(chi2, 1e-300) / n.size) + 2 * m.k
    return {"model": m.name, **dict(zip(m.params, map(float, theta))),
            **{k: float(v) for k, v in m.report(theta).items()},
            "eps": float(eps_of(theta[0])), "theta": theta, "chi2": chi2, "aic": float(aic), "n_params": m.k}


def fit_batched(n: np.ndarray, f_batch: np.ndarray, model: str | Model, theta0: np.ndarray, sigma=None,
                iterations: int = 20) -> np.ndarray:
    """Fit every row of ``f_batch`` (R, m) at once: bounded Levenberg-Marquardt, returns theta (R, k).

    ``theta0``: start (k,) or (R, k); ``sigma``: (m,), (R, m) or None.
    Marquardt-scaled damping per row (x1/3 on an accepted step, x10 on a rejected one); steps are
    projected onto the bounds, and parameters on a bound whose gradient points outward are held.
    """
    m, n = _model(model), np.asarray(n, float)
    y = np.atleast_2d(np.asarray(f_batch, float))
    w = _weights(sigma, n.size)
    lo, hi = np.array(m.lower), np.array(m.upper)
    theta = np.clip(np.broadcast_to(np.asarray(theta0, float), (len(y), m.k)), lo, hi)
    res = (m.value(n, theta) - y) * w
    cost = (res**2).sum(-1)
    lam = np.full(len(y), 1e-3)
    eye = np.eye(m.k, dtype=bool)
    for _ in range(iterations):
        jac = m.jac(n, theta) * w[..., None]
        jac_t = jac.transpose(0, 2, 1)
        grad, hess = (jac_t @ res[..., None])[..., 0], jac_t @ jac
        free = ~(((theta <= lo) & (grad > 0)) | ((theta >= hi) & (grad < 0)))
        diag = np.diagonal(hess, axis1=1, axis2=2)
        diag = np.maximum(diag, 1e-12 * diag.max(-1, keepdims=True) + 1e-300)
        damped = np.where(free[:, :, None] & free[:, None, :], hess, 0.0)
        damped = damped + eye * np.where(free, lam[:, None] * diag, 1.0)[:, None, :]
        step = -np.linalg.solve(damped, (grad * free)[..., None])[..., 0]
        trial = np.clip(theta + step, lo, hi)
        res_t = (m.value(n, trial) - y) * w
        cost_t = (res_t**2).sum(-1)
        ok = cost_t < cost
        theta, res = np.where(ok[:, None], trial, theta), np.where(ok[:, None], res_t, res)
        cost = np.where(ok, cost_t, cost)
        lam = np.clip(np.where(ok, lam / 3, lam * 10), 1e-12, 1e12)
    return theta


def bootstrap(n: np.ndarray, f_seq: np.ndarray, model: str | Model, resamples: int = 200, seed: int = 0,
              level: float = 0.95, sigma_from_sem: bool = True) -> dict:
    """Point estimates (full-data fit) and percentile bootstrap intervals of EPS and A.

    The S sequences (rows of ``f_seq``, (S, m)) are resampled with replacement ``resamples`` times
    (numpy default_rng(seed)); each resampled mean decay is refitted by ``fit_batched``, warm-started
    from the full-data fit (so the resamples stay in its basin), with sigma its own SEM (``sem``) or
    unweighted. Returns eps, A, their ``level`` intervals, ``resamples``, ``level`` and the full-data ``fit``.
    """
    if resamples < 1:
        raise ValueError("bootstrap needs at least one resample")
    m, n, f_seq = _model(model), np.asarray(n, float), np.asarray(f_seq, float)
    fit = fit_decay(n, f_seq.mean(axis=0), m, sem(f_seq) if sigma_from_sem else None)
    idx = np.random.default_rng(seed).integers(0, f_seq.shape[0], size=(resamples, f_seq.shape[0]))
    boot = f_seq[idx]
    theta = fit_batched(n, boot.mean(axis=1), m, fit["theta"], sem(boot) if sigma_from_sem else None)
    q = [(1 - level) / 2, (1 + level) / 2]
    eps_lo, eps_hi = np.quantile(eps_of(theta[:, 0]), q)
    a_lo, a_hi = np.quantile(m.report(theta)["A"], q)
    return {"model": m.name, "eps": fit["eps"], "eps_ci_low": float(eps_lo), "eps_ci_high": float(eps_hi),
            "A": fit["A"], "A_ci_low": float(a_lo), "A_ci_high": float(a_hi), "resamples": resamples,
            "level": level, "fit": fit}


def select_model(fits: dict[str, dict]) -> str:
    """The model the figures use: ``leakage_spam`` or ``standard_spam`` (``fits``: ``fit_decay`` results by name).

    Leakage is chosen only if (i) its AIC is lower than the standard one's by more than ``AIC_MARGIN``
    (10: strong evidence for the extra decay), (ii) its asymptote A is below ``LEAKAGE_ASYMPTOTE``
    (0.45: population lost towards the three-level value 1/3, not the two-level 1/2) and (iii) its
    fast decay, whose alpha gives EPS, carries the larger amplitude (B >= C, as 1/2 >= 1/2 - A in
    the leakage model; this rejects fits where the fast term only absorbs the first points).
    Otherwise the standard family.
    """
    std, leak = fits["standard_spam"], fits["leakage_spam"]
    better = leak["aic"] < std["aic"] - AIC_MARGIN and leak["A"] < LEAKAGE_ASYMPTOTE and leak["B"] >= leak["C"]
    return "leakage_spam" if better else "standard_spam"


def fit_case(n: np.ndarray, f_seq: np.ndarray, resamples: int, seed: int, sigma_from_sem: bool = True) -> pd.DataFrame:
    """All ``MODELS`` fitted to one case (``bootstrap``), one row each; ``selected`` marks ``select_model``.

    sigma of each mean point: its SEM over sequences floored at ``SEM_FLOOR`` (unweighted if not
    ``sigma_from_sem``). gamma is nan for the standard models; B is 1 - A for ``standard`` and 1/2
    for ``leakage``; C, the slow amplitude, is 1/2 - A for ``leakage`` and nan for the standard models.
    """
    f_seq = np.asarray(f_seq, float)
    boots = {name: bootstrap(n, f_seq, name, resamples, seed, sigma_from_sem=sigma_from_sem) for name in MODELS}
    chosen = select_model({name: b["fit"] for name, b in boots.items()})
    rows = [{"model": name, "selected": name == chosen,
             **{k: b[k] for k in ("eps", "eps_ci_low", "eps_ci_high", "A", "A_ci_low", "A_ci_high")},
             **{k: b["fit"][k] for k in ("alpha", "gamma", "B", "C", "aic")},
             "n_sequences": f_seq.shape[0], "resamples": resamples} for name, b in boots.items()]
    return pd.DataFrame(rows)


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
    sigma = np.maximum((hi - lo) / (2 * stats.norm.ppf((1 + ci_level) / 2)), 1e-15)
    x = np.stack([np.ones_like(t), t], axis=-1) / sigma[:, None]
    cov = np.linalg.inv(x.T @ x)
    coef = cov @ x.T @ (y / sigma)
    red_chi2 = float(((x @ coef - y / sigma) ** 2).sum() / (t.size - 2))
    half = stats.t.ppf((1 + level) / 2, t.size - 2) * np.sqrt(cov[0, 0] * max(red_chi2, 1.0))
    return {"slope_per_ns": float(coef[1]), "intercept": float(coef[0]), "intercept_ci_low": float(coef[0] - half),
            "intercept_ci_high": float(coef[0] + half), "reduced_chi2": red_chi2, "n_points": int(t.size)}


def leakage_rates(n: np.ndarray, p2_mean: np.ndarray) -> dict:
    """Leakage L and seepage S per step (Wood & Gambetta 2018) from the mean leaked population P2(N).

    Fits P2(N) = p_inf + (p0 - p_inf) lambda^N with lambda = 1 - L - S = exp(-rate) (the exact form of
    the two-state Markov chain; the exponential exp(-(L+S) N) to first order), L = p_inf (L + S),
    S = (1 - p_inf)(L + S). A P2 that does not change with N (peak-to-peak < 1e-9) shows no
    leakage dynamics: zero rates, p2_inf its mean.
    """
    n, p2 = np.asarray(n, float), np.asarray(p2_mean, float)
    if np.ptp(p2) < 1e-9:
        return {"leakage_per_step": 0.0, "seepage_per_step": 0.0, "p2_inf": float(p2.mean())}
    rate, p_inf, _ = _least_squares(n, p2, _SEEPAGE, None)
    total = 1 - np.exp(-rate)
    return {"leakage_per_step": float(p_inf * total), "seepage_per_step": float((1 - p_inf) * total),
            "p2_inf": float(p_inf)}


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
