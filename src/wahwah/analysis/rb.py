"""Randomized-benchmarking decay fits, bootstrap intervals and model choice (supplement, "Randomized benchmarking").

Input of one RB case: the data points N (number of pi/2 pulses) and the fidelity F[s, N] of each of
S sequences (population of the ideal final state, in [0, 1]). The mean decay F(N) over sequences is
fitted with one of ``MODELS`` (``wahwah.analysis.rb_models``; EPS = (1 - exp(-alpha)) / 2, A the
asymptote). Initial guesses: a grid over the rates with the amplitudes solved by weighted least
squares; the best starts are refined by a batched, bounded Levenberg-Marquardt (``fit_batched``) and
the best of them polished by scipy's trust-region reflective method. Intervals come from a bootstrap
over sequences whose resamples are refitted by ``fit_batched``, warm-started from the full-data fit.

Everything is batched over cases as well (``fit_cases``, ``fit_decays``, ``leakage_rates_many``): one
rule's cases (all t_s, modes and pulses of one t_g) and all their resamples go through one
Levenberg-Marquardt per model, whose rows are independent, so a case's result is the same alone or
in a batch (``fit_case`` is ``fit_cases`` of one case).
EPS(t_s) extrapolations and the selection of a case's rows: ``wahwah.analysis.rb_tables``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.rb_models import MODELS, SEEPAGE, Model, eps_of
from wahwah.analysis.rb_tables import CASE_COLUMNS, extrapolations, linear_extrapolation, select_case

__all__ = ["AIC_MARGIN", "CASE_COLUMNS", "LEAKAGE_ASYMPTOTE", "MODELS", "Model", "SEM_FLOOR", "bootstrap", "eps_of",
           "extrapolations", "fit_batched", "fit_case", "fit_cases", "fit_decay", "fit_decays", "initial_guesses",
           "leakage_rates", "leakage_rates_many", "linear_extrapolation", "select_case", "select_model", "sem"]

SEM_FLOOR = 1e-6  # smallest sigma of a mean point (zero-noise synthetic data)
BOOTSTRAP_RTOL = 1e-8  # a resample's refit stops once an accepted step is this small (relative)
LM_BLOCK_ROWS = 1024  # rows per block of the batched Levenberg-Marquardt
AIC_MARGIN = 10.0  # AIC drop the leakage family must achieve to be selected
LEAKAGE_ASYMPTOTE = 0.45  # ... with an asymptote below this (two-level depolarisation gives 1/2)


def sem(f_seq: np.ndarray, floor: float = SEM_FLOOR) -> np.ndarray:
    """Standard error of the mean over sequences (axis -2 of (..., S, m)) of each point, floored at ``floor``."""
    f_seq = np.asarray(f_seq, float)
    return np.maximum(f_seq.std(axis=-2, ddof=1) / np.sqrt(f_seq.shape[-2]), floor)


def _model(model: str | Model) -> Model:
    return MODELS[model] if isinstance(model, str) else model


def _weights(sigma, m: int) -> np.ndarray:
    return np.ones(m) if sigma is None else 1.0 / np.asarray(sigma, float)


def _grid_starts(ns: np.ndarray, fs: np.ndarray, m: Model, ws: np.ndarray, starts: int) -> list[np.ndarray]:
    """:func:`initial_guesses` of C cases at once: ns, fs, ws (C, m) -> one (<= starts, k) array per case."""
    rates = np.stack([m.grid(n) for n in ns])  # (C, G, r)
    theta = np.concatenate([rates, np.zeros(rates.shape[:-1] + (m.k - m.n_rates,))], axis=-1)
    offset, design = m.terms(ns[:, None, :], theta)  # (C, G, m), (C, G, m, q)
    amp = (np.linalg.pinv(design * ws[:, None, :, None]) @ ((fs[:, None] - offset) * ws[:, None])[..., None])[..., 0]
    theta[..., m.n_rates:] = np.clip(amp, m.lower[m.n_rates:], m.upper[m.n_rates:])
    cost = (((m.value(ns[:, None, :], theta) - fs[:, None]) * ws[:, None]) ** 2).sum(-1)  # (C, G)
    log_rates = np.log(np.maximum(rates, 1e-300))
    out = []
    for c in range(len(ns)):
        taken: list[int] = []
        for i in np.argsort(cost[c]):
            if all(np.abs(log_rates[c, i] - log_rates[c, j]).max() > 1.0 for j in taken):
                taken.append(i)
                if len(taken) == starts:
                    break
        out.append(theta[c, taken])
    return out


def initial_guesses(n: np.ndarray, f: np.ndarray, model: str | Model, sigma=None, starts: int = 3) -> np.ndarray:
    """Up to ``starts`` thetas (starts, k) from the rate grid, amplitudes by weighted least squares (clipped).

    The best grid point first, then the next best whose rates differ from every one taken by more
    than a factor e (one start per basin, e.g. both orderings of two rates).
    """
    n, f = np.asarray(n, float), np.asarray(f, float)
    return _grid_starts(n[None], f[None], _model(model), _weights(sigma, n.size)[None], starts)[0]


def _least_squares(ns: np.ndarray, fs: np.ndarray, m: Model, sigmas) -> np.ndarray:
    """Bounded weighted least squares of C cases (ns, fs, sigmas (C, m); sigmas None: unweighted) -> theta (C, k).

    Every case's starts (:func:`initial_guesses`) refined at once (``fit_batched``, all cases in one
    batch), the best of each case polished by scipy's trust-region reflective method (analytic Jacobian).
    """
    from scipy.optimize import least_squares  # imported where used: the tables and figures importing this module never fit

    ws = np.ones(ns.shape) if sigmas is None else 1.0 / np.asarray(sigmas, float)
    starts = _grid_starts(ns, fs, m, ws, 3)
    count = np.array([len(s) for s in starts])
    rows = np.repeat(np.arange(len(ns)), count)
    refined = fit_batched(ns[rows], fs[rows], m, np.concatenate(starts), None if sigmas is None else sigmas[rows],
                          iterations=40, rtol=0.0)
    cost = (((m.value(ns[rows], refined) - fs[rows]) * ws[rows]) ** 2).sum(-1)
    first = np.cumsum(count) - count
    out = np.empty((len(ns), m.k))
    for c, (n, f, w) in enumerate(zip(ns, fs, ws)):
        best = refined[first[c] + np.argmin(cost[first[c]: first[c] + count[c]])]
        out[c] = least_squares(lambda th: (m.value(n, th) - f) * w, best, jac=lambda th: m.jac(n, th) * w[:, None],
                               bounds=(m.lower, m.upper), method="trf", x_scale="jac", ftol=1e-12, xtol=1e-12,
                               gtol=1e-12, max_nfev=300).x
    return out


def fit_decays(ns: np.ndarray, f_means: np.ndarray, model: str | Model, sigmas=None) -> list[dict]:
    """:func:`fit_decay` of C cases at once (ns, f_means and sigmas (C, m) or sigmas None)."""
    m, ns, fs = _model(model), np.asarray(ns, float), np.asarray(f_means, float)
    thetas = _least_squares(ns, fs, m, sigmas)
    ws = np.ones(ns.shape) if sigmas is None else 1.0 / np.asarray(sigmas, float)
    chi2 = (((m.value(ns, thetas) - fs) * ws) ** 2).sum(-1)
    size = ns.shape[-1]
    out = []
    for theta, c2 in zip(thetas, chi2):
        c2 = float(c2)
        aic = c2 + 2 * m.k if sigmas is not None else size * np.log(max(c2, 1e-300) / size) + 2 * m.k
        out.append({"model": m.name, **dict(zip(m.params, map(float, theta))),
                    **{k: float(v) for k, v in m.report(theta).items()},
                    "eps": float(eps_of(theta[0])), "theta": theta, "chi2": c2, "aic": float(aic), "n_params": m.k})
    return out


def fit_decay(n: np.ndarray, f_mean: np.ndarray, model: str | Model, sigma=None) -> dict:
    """Weighted least-squares fit of the mean decay F(N) (sigma: per-point standard errors, or None).

    Returns the fitted parameters by name, the reported alpha, gamma, B, C, A, ``eps``, ``theta``
    (fitted vector), ``chi2`` (sum of squared weighted residuals; plain RSS when sigma is None),
    ``n_params`` and ``aic``: with sigma, the Gaussian AIC with known errors chi2 + 2k; without,
    m log(RSS / m) + 2k (RSS floored at 1e-300).
    """
    n, f = np.asarray(n, float), np.asarray(f_mean, float)
    return fit_decays(n[None], f[None], model, None if sigma is None else np.asarray(sigma, float)[None])[0]


def fit_batched(n: np.ndarray, f_batch: np.ndarray, model: str | Model, theta0: np.ndarray, sigma=None,
                iterations: int = 20, rtol: float = 1e-10) -> np.ndarray:
    """Fit every row of ``f_batch`` (R, m) at once: bounded Levenberg-Marquardt, returns theta (R, k).

    ``n``: (m,) or (R, m); ``theta0``: start (k,) or (R, k); ``sigma``: (m,), (R, m) or None.
    Marquardt-scaled damping per row (x1/3 on an accepted step, x10 on a rejected one); steps are
    projected onto the bounds, and parameters on a bound whose gradient points outward are held.
    A row stops after ``iterations`` iterations, or earlier once an accepted step moved none of its
    parameters by more than ``rtol`` of its size (0: never early). Rows are independent, and go
    through in blocks of ``LM_BLOCK_ROWS`` (the same numbers as all at once; the block's arrays stay in cache).
    """
    m, n = _model(model), np.asarray(n, float)
    y = np.atleast_2d(np.asarray(f_batch, float))
    w = np.broadcast_to(_weights(sigma, n.shape[-1]), y.shape)
    n = np.broadcast_to(n, y.shape)
    lo, hi = np.array(m.lower), np.array(m.upper)
    theta = np.clip(np.broadcast_to(np.asarray(theta0, float), (len(y), m.k)), lo, hi)
    for b in range(0, len(y), LM_BLOCK_ROWS):
        block = slice(b, b + LM_BLOCK_ROWS)
        theta[block] = _levenberg_marquardt(n[block], y[block], w[block], m, theta[block], iterations, rtol)
    return theta


def _levenberg_marquardt(n: np.ndarray, y: np.ndarray, w: np.ndarray, m: Model, theta: np.ndarray, iterations: int,
                         rtol: float) -> np.ndarray:
    """:func:`fit_batched` of one block: n, y, w (R, m), theta (R, k) the clipped start."""
    lo, hi = np.array(m.lower), np.array(m.upper)
    theta = theta.copy()
    e = m.decays(n, theta)  # the exponentials at theta, kept: each iteration takes only the trial's
    res = (m.value(n, theta, e) - y) * w
    cost = (res**2).sum(-1)
    lam = np.full(len(y), 1e-3)
    eye = np.eye(m.k, dtype=bool)
    rows = np.arange(len(y))  # the rows still iterating
    for _ in range(iterations):
        if not len(rows):
            break
        th, r, nr, wr, yr, lr = theta[rows], res[rows], n[rows], w[rows], y[rows], lam[rows]
        jac = m.jac(nr, th, tuple(x[rows] for x in e)) * wr[..., None]
        jac_t = jac.transpose(0, 2, 1)
        grad, hess = (jac_t @ r[..., None])[..., 0], jac_t @ jac
        free = ~(((th <= lo) & (grad > 0)) | ((th >= hi) & (grad < 0)))
        diag = np.diagonal(hess, axis1=1, axis2=2)
        diag = np.maximum(diag, 1e-12 * diag.max(-1, keepdims=True) + 1e-300)
        damped = np.where(free[:, :, None] & free[:, None, :], hess, 0.0)
        damped = damped + eye * np.where(free, lr[:, None] * diag, 1.0)[:, None, :]
        step = -np.linalg.solve(damped, (grad * free)[..., None])[..., 0]
        trial = np.clip(th + step, lo, hi)
        e_t = m.decays(nr, trial)
        res_t = (m.value(nr, trial, e_t) - yr) * wr
        cost_t = (res_t**2).sum(-1)
        ok = cost_t < cost[rows]
        acc = rows[ok]
        theta[acc], res[acc], cost[acc] = trial[ok], res_t[ok], cost_t[ok]
        for x, x_t in zip(e, e_t):
            x[acc] = x_t[ok]
        lam[rows] = np.clip(np.where(ok, lr / 3, lr * 10), 1e-12, 1e12)
        still = ~(ok & (np.abs(trial - th) <= rtol * np.abs(th)).all(-1))
        rows = rows[still]
    return theta


def _resamples(f_seq: np.ndarray, resamples: int, seed: int, sigma_from_sem: bool):
    """Means (R, m) of ``resamples`` resamples of the sequences (numpy default_rng(seed)), and their SEMs (or None)."""
    if resamples < 1:
        raise ValueError("bootstrap needs at least one resample")
    idx = np.random.default_rng(seed).integers(0, f_seq.shape[0], size=(resamples, f_seq.shape[0]))
    boot = f_seq[idx]
    return boot.mean(axis=1), sem(boot) if sigma_from_sem else None


def _bootstraps(ns: np.ndarray, f_seqs: list[np.ndarray], m: Model, draws: list, level: float,
                sigma_from_sem: bool) -> list[dict]:
    """:func:`bootstrap` of C cases of one length m: ns (C, m), f_seqs (S_c, m) each, draws (means, sems) each."""
    fits = fit_decays(ns, np.stack([f.mean(axis=0) for f in f_seqs]), m,
                      np.stack([sem(f) for f in f_seqs]) if sigma_from_sem else None)
    r = np.array([len(means) for means, _ in draws])
    rows = np.repeat(np.arange(len(ns)), r)
    theta = fit_batched(ns[rows], np.concatenate([means for means, _ in draws]), m,
                        np.stack([fit["theta"] for fit in fits])[rows],
                        np.concatenate([s for _, s in draws]) if sigma_from_sem else None, rtol=BOOTSTRAP_RTOL)
    q = [(1 - level) / 2, (1 + level) / 2]
    out, first = [], np.cumsum(r) - r
    for c, fit in enumerate(fits):
        th = theta[first[c]: first[c] + r[c]]
        eps_lo, eps_hi = np.quantile(eps_of(th[:, 0]), q)
        a_lo, a_hi = np.quantile(m.report(th)["A"], q)
        out.append({"model": m.name, "eps": fit["eps"], "eps_ci_low": float(eps_lo), "eps_ci_high": float(eps_hi),
                    "A": fit["A"], "A_ci_low": float(a_lo), "A_ci_high": float(a_hi), "resamples": int(r[c]),
                    "level": level, "fit": fit})
    return out


def bootstrap(n: np.ndarray, f_seq: np.ndarray, model: str | Model, resamples: int = 200, seed: int = 0,
              level: float = 0.95, sigma_from_sem: bool = True) -> dict:
    """Point estimates (full-data fit) and percentile bootstrap intervals of EPS and A.

    The S sequences (rows of ``f_seq``, (S, m)) are resampled with replacement ``resamples`` times
    (numpy default_rng(seed)); each resampled mean decay is refitted by ``fit_batched``, warm-started
    from the full-data fit (so the resamples stay in its basin), with sigma its own SEM (``sem``) or
    unweighted. Returns eps, A, their ``level`` intervals, ``resamples``, ``level`` and the full-data ``fit``.
    """
    n, f_seq = np.asarray(n, float), np.asarray(f_seq, float)
    draws = [_resamples(f_seq, resamples, seed, sigma_from_sem)]
    return _bootstraps(n[None], [f_seq], _model(model), draws, level, sigma_from_sem)[0]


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


def fit_cases(cases, resamples: int, seeds, sigma_from_sem: bool = True) -> list[pd.DataFrame]:
    """:func:`fit_case` of every (n, f_seq) of ``cases`` (with its seed of ``seeds``), all in one batch per model.

    Cases with as many data points share each model's batched fits (their point fits, then all their
    resamples); the result of each case is what :func:`fit_case` gives it alone.
    """
    cases = [(np.asarray(n, float), np.asarray(f, float)) for n, f in cases]
    seeds = list(seeds)
    draws = [_resamples(f, resamples, seed, sigma_from_sem) for (_, f), seed in zip(cases, seeds)]
    boots: list[dict] = [{} for _ in cases]
    for size in dict.fromkeys(n.size for n, _ in cases):
        group = [c for c, (n, _) in enumerate(cases) if n.size == size]
        ns = np.stack([cases[c][0] for c in group])
        for name, m in MODELS.items():
            for c, b in zip(group, _bootstraps(ns, [cases[c][1] for c in group], m, [draws[c] for c in group], 0.95,
                                               sigma_from_sem)):
                boots[c][name] = b
    frames = []
    for (_, f_seq), by_model in zip(cases, boots):
        chosen = select_model({name: b["fit"] for name, b in by_model.items()})
        rows = [{"model": name, "selected": name == chosen,
                 **{k: b[k] for k in ("eps", "eps_ci_low", "eps_ci_high", "A", "A_ci_low", "A_ci_high")},
                 **{k: b["fit"][k] for k in ("alpha", "gamma", "B", "C", "aic")},
                 "n_sequences": f_seq.shape[0], "resamples": resamples} for name, b in by_model.items()]
        frames.append(pd.DataFrame(rows))
    return frames


def fit_case(n: np.ndarray, f_seq: np.ndarray, resamples: int, seed: int, sigma_from_sem: bool = True) -> pd.DataFrame:
    """All ``MODELS`` fitted to one case (``bootstrap``), one row each; ``selected`` marks ``select_model``.

    sigma of each mean point: its SEM over sequences floored at ``SEM_FLOOR`` (unweighted if not
    ``sigma_from_sem``). gamma is nan for the standard models; B is 1 - A for ``standard`` and 1/2
    for ``leakage``; C, the slow amplitude, is 1/2 - A for ``leakage`` and nan for the standard models.
    """
    return fit_cases([(n, f_seq)], resamples, [seed], sigma_from_sem)[0]


def leakage_rates_many(ns: np.ndarray, p2_means: np.ndarray) -> list[dict]:
    """:func:`leakage_rates` of C mean leaked populations at once (ns, p2_means (C, m))."""
    ns, p2 = np.atleast_2d(np.asarray(ns, float)), np.atleast_2d(np.asarray(p2_means, float))
    out: list[dict] = [{"leakage_per_step": 0.0, "seepage_per_step": 0.0, "p2_inf": float(p.mean())} for p in p2]
    moving = np.flatnonzero(np.ptp(p2, axis=-1) >= 1e-9)
    if len(moving):
        for c, (rate, p_inf, _) in zip(moving, _least_squares(ns[moving], p2[moving], SEEPAGE, None)):
            total = 1 - np.exp(-rate)
            out[c] = {"leakage_per_step": float(p_inf * total), "seepage_per_step": float((1 - p_inf) * total),
                      "p2_inf": float(p_inf)}
    return out


def leakage_rates(n: np.ndarray, p2_mean: np.ndarray) -> dict:
    """Leakage L and seepage S per step (Wood & Gambetta 2018) from the mean leaked population P2(N).

    Fits P2(N) = p_inf + (p0 - p_inf) lambda^N with lambda = 1 - L - S = exp(-rate) (the exact form of
    the two-state Markov chain; the exponential exp(-(L+S) N) to first order), L = p_inf (L + S),
    S = (1 - p_inf)(L + S). A P2 that does not change with N (peak-to-peak < 1e-9) shows no
    leakage dynamics: zero rates, p2_inf its mean.
    """
    return leakage_rates_many(np.asarray(n, float)[None], np.asarray(p2_mean, float)[None])[0]
