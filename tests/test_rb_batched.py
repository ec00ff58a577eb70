"""The batched RB fits (analysis.rb.fit_cases) against a slow reference: scipy curve_fit per resample, per case."""

import numpy as np
import pytest
from scipy.optimize import curve_fit

from wahwah.analysis.rb import fit_case, fit_cases, leakage_rates, leakage_rates_many, sem
from wahwah.analysis.rb_models import MODELS, eps_of

N = np.unique(np.round(np.linspace(0, 90, 15)))
RESAMPLES = 40


def sequences(eps, b, a, s, seed, shots=200):
    """(s, points) fidelities of s sequences: binomial shot noise around B exp(-alpha N) + A."""
    f = b * np.exp(-(-np.log(1 - 2 * eps)) * N) + a
    return np.random.default_rng(seed).binomial(shots, f, size=(s, N.size)) / shots


def slow_fit(f_seq, p0):
    """B exp(-alpha N) + A by curve_fit on the mean with its SEM as sigma, bounds as standard_spam's."""
    m = MODELS["standard_spam"]
    theta, _ = curve_fit(lambda n, alpha, b, a: b * np.exp(-alpha * n) + a, N, f_seq.mean(axis=0), p0=p0,
                         sigma=sem(f_seq), absolute_sigma=True, bounds=(m.lower, m.upper), xtol=1e-14, ftol=1e-14,
                         gtol=1e-14, max_nfev=10000)
    return theta


CASES = [(0.004, 0.46, 0.5, 12, 1), (0.02, 0.4, 0.55, 16, 2), (0.008, 0.3, 0.6, 12, 3)]


@pytest.fixture(scope="module")
def batched():
    cases = [(N, sequences(*c)) for c in CASES]
    return cases, fit_cases(cases, RESAMPLES, [10 + i for i in range(len(cases))])


def test_batched_point_estimates_and_intervals_equal_curve_fit_per_resample(batched):
    """standard_spam's EPS, A and their 95 % bootstrap intervals: one curve_fit per resample, the same draws."""
    cases, fits = batched
    for i, ((n, f_seq), fit) in enumerate(zip(cases, fits)):
        row = fit[fit.model == "standard_spam"].iloc[0]
        theta = slow_fit(f_seq, [0.01, 0.5, 0.5])
        assert row.eps == pytest.approx(float(eps_of(theta[0])), rel=1e-6)
        assert row.A == pytest.approx(theta[2], rel=1e-6)
        idx = np.random.default_rng(10 + i).integers(0, len(f_seq), size=(RESAMPLES, len(f_seq)))
        boot = np.array([slow_fit(f_seq[k], theta) for k in idx])
        eps_ci = np.quantile(eps_of(boot[:, 0]), [0.025, 0.975])
        a_ci = np.quantile(boot[:, 2], [0.025, 0.975])
        # the batched resample fits stop after 20 Levenberg-Marquardt iterations: equal to ~1e-3 (the goal: 10 %)
        assert [row.eps_ci_low, row.eps_ci_high] == pytest.approx(eps_ci, rel=1e-2)
        assert [row.A_ci_low, row.A_ci_high] == pytest.approx(a_ci, rel=1e-2)
        assert row.eps_ci_low < row.eps < row.eps_ci_high


def test_a_case_in_a_batch_equals_the_case_alone(batched):
    cases, fits = batched
    for i, ((n, f_seq), fit) in enumerate(zip(cases, fits)):
        alone = fit_case(n, f_seq, RESAMPLES, 10 + i)
        assert alone.equals(fit)
    # cases of different lengths are grouped, each still as alone
    short = (N[:10], cases[0][1][:, :10])
    mixed = fit_cases([short, cases[1]], RESAMPLES, [5, 11])
    assert mixed[0].equals(fit_case(*short, RESAMPLES, 5)) and mixed[1].equals(fits[1])


def test_batched_leakage_rates_equal_one_by_one():
    rng = np.random.default_rng(4)
    p2 = [0.02 * (1 - np.exp(-0.03 * N)) + 1e-4 * rng.standard_normal(N.size), np.full(N.size, 3e-3),
          0.01 + 0.005 * np.exp(-0.1 * N)]
    many = leakage_rates_many(np.stack([N] * 3), np.stack(p2))
    assert many == [leakage_rates(N, p) for p in p2]
    assert many[1] == {"leakage_per_step": 0.0, "seepage_per_step": 0.0, "p2_inf": pytest.approx(3e-3)}
    assert many[0]["leakage_per_step"] == pytest.approx(0.02 * (1 - np.exp(-0.03)), rel=0.1)


def test_blocks_of_the_batched_fit_give_the_numbers_of_one_block(batched, monkeypatch):
    """fit_batched goes through its rows in cache-sized blocks: rows are independent, so any block size
    gives the same bits (here 7 rows per block against all 3 x 40 resamples at once)."""
    import wahwah.analysis.rb as rb

    cases, fits = batched
    monkeypatch.setattr(rb, "LM_BLOCK_ROWS", 7)
    assert all(f.equals(g) for f, g in zip(fit_cases(cases, RESAMPLES, [10 + i for i in range(len(cases))]), fits))
