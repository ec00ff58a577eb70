"""Randomized-benchmarking decay models (supplement, "Randomized benchmarking"): F(N; theta) and its Jacobian.

Each model is F = B exp(-alpha N) + C exp(-gamma N) + A in its own parameters; alpha is its fast
decay rate per pi/2 pulse (the leakage models order their two rates, gamma = ratio alpha <= alpha),
the error per computational step is EPS = (1 - exp(-alpha)) / 2 and A is the asymptote. Every model
is linear in its amplitudes once its rates are fixed, F = offset(N) + design(N) @ amplitudes, which
gives the initial guesses of the fits (``wahwah.analysis.rb``) and half of the Jacobian. ``n`` may be
(m,) or one row per theta, (..., m).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np


@dataclass(frozen=True)
class Model:
    """A decay model F(N; theta), theta = (rates..., amplitudes...), F = offset + design @ amplitudes.

    ``terms(n, theta)`` -> offset (..., m), design (..., m, q) from the rates in theta;
    ``rate_jac(n, theta)`` -> dF/d rates (..., m, r); ``grid(n)`` -> rate grid (G, r) for the
    initial guess; ``report(theta)`` -> alpha, gamma, B, C, A (nan where the model has none) of
    F = B exp(-alpha N) + C exp(-gamma N) + A. The rates are alpha and, for two, ratio alpha: their
    exponentials (``decays``) may be passed to ``terms``, ``rate_jac``, ``value`` and ``jac`` as ``e``
    (computed once for both; the fields ``terms_of`` and ``rate_jac_of`` take them as (n, theta, e)).
    """

    name: str
    formula: str
    params: tuple[str, ...]
    meaning: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    n_rates: int
    terms_of: Callable
    rate_jac_of: Callable
    grid: Callable
    report: Callable

    @property
    def k(self) -> int:
        return len(self.params)

    def decays(self, n: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, ...]:
        """exp(-alpha N) and, for two rates, exp(-ratio alpha N), each (..., m)."""
        first = _decay(theta[..., 0], n)
        return (first,) if self.n_rates == 1 else (first, _decay(theta[..., 0] * theta[..., 1], n))

    def terms(self, n: np.ndarray, theta: np.ndarray, e=None) -> tuple[np.ndarray, np.ndarray]:
        """offset (..., m) and design (..., m, q)."""
        return self.terms_of(n, theta, self.decays(n, theta) if e is None else e)

    def rate_jac(self, n: np.ndarray, theta: np.ndarray, e=None) -> np.ndarray:
        """dF/d rates (..., m, r)."""
        return self.rate_jac_of(n, theta, self.decays(n, theta) if e is None else e)

    def value(self, n: np.ndarray, theta: np.ndarray, e=None) -> np.ndarray:
        """F(N) (..., m) for theta (..., k)."""
        offset, design = self.terms(n, theta, e)
        return offset + (design @ theta[..., self.n_rates:, None])[..., 0]

    def jac(self, n: np.ndarray, theta: np.ndarray, e=None) -> np.ndarray:
        """dF/dtheta (..., m, k)."""
        e = self.decays(n, theta) if e is None else e
        return np.concatenate([self.rate_jac(n, theta, e), self.terms(n, theta, e)[1]], axis=-1)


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


def _standard_terms(n, th, e):
    return e[0], (1 - e[0])[..., None]


def _standard_rate_jac(n, th, e):
    return (-n * (1 - th[..., 1, None]) * e[0])[..., None]


def _leakage_terms(n, th, e):
    ea, eg = e
    return 0.5 * ea + 0.5 * eg, (1 - eg)[..., None]


def _leakage_rate_jac(n, th, e):
    alpha, r, c = th[..., 0, None], th[..., 1, None], 0.5 - th[..., 2, None]
    ea, eg = e
    return np.stack([-n * (0.5 * ea + r * c * eg), -alpha * n * c * eg], axis=-1)


def _spam_terms(n, th, e):
    return np.zeros_like(e[0]), np.stack([e[0], np.ones_like(e[0])], axis=-1)


def _spam_rate_jac(n, th, e):
    return (-n * th[..., 1, None] * e[0])[..., None]


def _leakage_spam_terms(n, th, e):
    ea, eg = e
    return np.zeros_like(ea), np.stack([ea, eg, np.ones_like(ea)], axis=-1)


def _leakage_spam_rate_jac(n, th, e):
    alpha, r, b, c = (th[..., i, None] for i in range(4))
    ea, eg = e
    return np.stack([-n * (b * ea + r * c * eg), -alpha * n * c * eg], axis=-1)


def _seepage_terms(n, th, e):
    return np.zeros_like(e[0]), np.stack([1 - e[0], e[0]], axis=-1)


def _seepage_rate_jac(n, th, e):
    return (-n * (th[..., 2, None] - th[..., 1, None]) * e[0])[..., None]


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
SEEPAGE = Model("seepage", "p_inf (1 - lambda^N) + p0 lambda^N", ("rate", "p_inf", "p0"),
                ("-log lambda per step", "stationary leaked population", "leaked population at N = 0"),
                (0.0, 0.0, 0.0), (np.inf, 1.0, 1.0), 1, _seepage_terms, _seepage_rate_jac, _rate_grid,
                lambda th: {})


def eps_of(alpha):
    """Error per computational step EPS = (1 - exp(-alpha)) / 2."""
    return 0.5 * (1 - np.exp(-np.asarray(alpha)))
