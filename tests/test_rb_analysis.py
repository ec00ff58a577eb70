"""RB decay models, batched bootstrap, model selection, EPS(t_s) extrapolation and leakage rates (analysis.rb)."""

import numpy as np
import pytest
from scipy import stats

from wahwah.analysis.rb import (MODELS, bootstrap, eps_of, fit_batched, fit_case, fit_decay, initial_guesses,
                                leakage_rates, linear_extrapolation, select_model, sem)

Z95 = stats.norm.ppf(0.975)
N = np.unique(np.round(np.linspace(0, 111, 30)))


def alpha_of(eps):
    return -np.log(1 - 2 * eps)


# model -> true theta (in the model's parameter order)
TRUTH = {
    "standard": [alpha_of(0.004), 0.5],
    "leakage": [alpha_of(0.05), 1 / 6, 1 / 3],  # A on its lower bound, gamma = alpha / 6
    "standard_spam": [alpha_of(0.004), 0.46, 0.5],
    "leakage_spam": [alpha_of(0.02), 0.2, 0.45, 0.15, 0.36],
}


def binomial_sequences(model, theta, s, seed, shots=100):
    """(s, points) per-sequence fidelities: shot noise around the model decay."""
    f = MODELS[model].value(N, np.asarray(theta, float))
    return np.random.default_rng(seed).binomial(shots, np.clip(f, 0, 1), size=(s, N.size)) / shots


@pytest.mark.parametrize("model", list(MODELS))
def test_analytic_jacobian_matches_finite_differences(model):
    m, theta = MODELS[model], np.array(TRUTH[model])
    h = 1e-7 * np.eye(m.k)
    numeric = np.stack([(m.value(N, theta + d) - m.value(N, theta - d)) / 2e-7 for d in h], axis=-1)
    assert m.jac(N, theta) == pytest.approx(numeric, abs=1e-7)


@pytest.mark.parametrize("weighted", [False, True])
@pytest.mark.parametrize("model", list(MODELS))
def test_noiseless_fit_recovers_parameters(model, weighted):
    m, theta = MODELS[model], np.array(TRUTH[model])
    f = m.value(N, theta)
    fit = fit_decay(N, f, model, sigma=np.full(N.size, 1e-6) if weighted else None)
    assert fit["eps"] == pytest.approx(eps_of(theta[0]), rel=1e-6)
    assert fit["A"] == pytest.approx(theta[-1], abs=1e-7)
    for name, value in zip(m.params, theta):
        assert fit[name] == pytest.approx(value, rel=1e-5, abs=1e-7)
    assert fit["n_params"] == m.k and fit["chi2"] < 1e-6
    if model.startswith("leakage"):
        assert fit["gamma"] < fit["alpha"]


def test_model_reports_common_parametrisation():
    """B e^{-alpha N} + C e^{-gamma N} + A rebuilt from the reported values is each model's own curve."""
    for model, theta in TRUTH.items():
        m = MODELS[model]
        r = {k: np.nan_to_num(float(v)) for k, v in m.report(np.array(theta)).items()}
        rebuilt = r["B"] * np.exp(-r["alpha"] * N) + r["C"] * np.exp(-r["gamma"] * N) + r["A"]
        assert rebuilt == pytest.approx(m.value(N, np.array(theta)), abs=1e-12), model


def test_aic_definitions():
    f = MODELS["standard_spam"].value(N, np.array(TRUTH["standard_spam"])) + 1e-3 * np.sin(N)
    plain = fit_decay(N, f, "standard_spam")
    assert plain["aic"] == pytest.approx(N.size * np.log(plain["chi2"] / N.size) + 6)
    sigma = np.full(N.size, 1e-3)
    known = fit_decay(N, f, "standard_spam", sigma=sigma)
    assert known["aic"] == pytest.approx(known["chi2"] + 6)
    assert known["chi2"] == pytest.approx(plain["chi2"] / 1e-6, rel=1e-6)


def test_fit_decay_takes_the_best_of_its_starts():
    """Noisy leakage data has a second, worse basin; the full-data fit must end in the best one."""
    f_seq = binomial_sequences("leakage", TRUTH["leakage"], 40, seed=1)
    f, sigma = f_seq.mean(axis=0), sem(f_seq)
    fit = fit_decay(N, f, "leakage", sigma)
    starts = initial_guesses(N, f, "leakage", sigma)
    local = fit_batched(N, np.tile(f, (len(starts), 1)), "leakage", starts, sigma, iterations=200)
    chi2 = (((MODELS["leakage"].value(N, local) - f) / sigma) ** 2).sum(axis=-1)
    assert chi2.max() > chi2.min() + 10
    assert fit["chi2"] == pytest.approx(chi2.min(), abs=1e-8)


@pytest.mark.parametrize("model", ["standard", "leakage", "standard_spam"])
def test_batched_fitter_matches_scipy(model):
    """From the grid guess (not the optimum), row 0 the full data (identity index), the rest resamples."""
    f_seq = binomial_sequences(model, TRUTH[model], 40, seed=7)
    idx = np.random.default_rng(1).integers(0, 40, size=(15, 40))
    rows = np.concatenate([f_seq[None], f_seq[idx]])
    means, sigma = rows.mean(axis=1), sem(rows)
    theta0 = initial_guesses(N, means[0], model, sigma[0])[0]
    batched = fit_batched(N, means, model, theta0, sigma)
    m = MODELS[model]
    assert np.all(batched >= m.lower) and np.all(batched <= m.upper)
    for row, mean, s in zip(batched, means, sigma):
        ref = fit_decay(N, mean, model, sigma=s)
        assert row == pytest.approx(ref["theta"], abs=1e-8)
        assert eps_of(row[0]) == pytest.approx(ref["eps"], abs=1e-9)
    if model == "leakage":  # the noisy A = 1/3 resamples put A on its bound
        assert np.any(batched[:, 2] == 1 / 3)


def test_bootstrap_interval_covers_true_eps_standard_spam():
    """95 % percentile intervals over 50 seeded data sets: coverage and width match the estimator's spread.

    50 repetitions resolve coverage to about +-3.5 %, hence the 86 % floor; the width check catches
    intervals that are too wide, which a coverage floor alone would pass.
    """
    theta = TRUTH["standard_spam"]
    true_eps = eps_of(theta[0])
    hits, half, point = [], [], []
    for rep in range(50):
        b = bootstrap(N, binomial_sequences("standard_spam", theta, 40, seed=100 + rep), "standard_spam",
                      resamples=200, seed=rep)
        assert b["resamples"] == 200 and b["eps_ci_low"] <= b["eps"] <= b["eps_ci_high"]
        hits.append(b["eps_ci_low"] <= true_eps <= b["eps_ci_high"])
        half.append((b["eps_ci_high"] - b["eps_ci_low"]) / 2)
        point.append(b["eps"])
    assert np.mean(hits) >= 0.86
    assert 0.75 < np.mean(half) / (1.96 * np.std(point, ddof=1)) < 1.3
    assert abs(np.mean(point) - true_eps) < 2 * np.std(point) / np.sqrt(50)


def test_bootstrap_interval_shrinks_with_more_sequences():
    theta = TRUTH["standard_spam"]

    def width(s, seed):
        b = bootstrap(N, binomial_sequences("standard_spam", theta, s, seed), "standard_spam", 200, seed)
        return b["eps_ci_high"] - b["eps_ci_low"], b["A_ci_high"] - b["A_ci_low"]

    w40, w160 = (np.mean([width(s, seed) for seed in range(5)], axis=0) for s in (40, 160))
    assert np.all(w160 < 0.65 * w40) and np.all(w160 > 0.35 * w40)  # ~ 1 / sqrt(S)


def test_bootstrap_is_reproducible_and_seeded():
    f_seq = binomial_sequences("standard_spam", TRUTH["standard_spam"], 40, seed=3)
    a, b, c = (bootstrap(N, f_seq, "standard_spam", 100, seed) for seed in (5, 5, 6))
    assert a["eps_ci_low"] == b["eps_ci_low"] and a["eps_ci_low"] != c["eps_ci_low"]


def gaussian_sequences(model, theta, seed, sd=0.02, s=40):
    f = MODELS[model].value(N, np.asarray(theta, float))
    return f + sd * np.random.default_rng(seed).standard_normal((s, N.size))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_select_model_picks_the_generating_family(seed):
    leak = gaussian_sequences("leakage", TRUTH["leakage"], seed)  # A = 1/3, EPS = 0.05
    std = gaussian_sequences("standard_spam", [alpha_of(0.01), 0.47, 0.5], seed)
    for f_seq, expected in ((leak, "leakage_spam"), (std, "standard_spam")):
        fits = {k: fit_decay(N, f_seq.mean(axis=0), k, sem(f_seq)) for k in ("standard_spam", "leakage_spam")}
        assert select_model(fits) == expected
    # on leakage data the standard fit is biased, the selected leakage fit is not
    fits = {k: fit_decay(N, leak.mean(axis=0), k, sem(leak)) for k in ("standard_spam", "leakage_spam")}
    assert abs(fits["leakage_spam"]["eps"] - 0.05) < 0.005 < abs(fits["standard_spam"]["eps"] - 0.05)


def test_select_model_rejects_leakage_with_two_level_asymptote_or_empty_fast_term():
    base = {"standard_spam": {"aic": 100.0}}
    assert select_model({**base, "leakage_spam": {"aic": 50.0, "A": 0.33, "B": 0.5, "C": 0.17}}) == "leakage_spam"
    assert select_model({**base, "leakage_spam": {"aic": 95.0, "A": 0.33, "B": 0.5, "C": 0.17}}) == "standard_spam"
    assert select_model({**base, "leakage_spam": {"aic": 50.0, "A": 0.49, "B": 0.3, "C": 0.2}}) == "standard_spam"
    assert select_model({**base, "leakage_spam": {"aic": 50.0, "A": 0.33, "B": 0.01, "C": 0.6}}) == "standard_spam"


def test_fit_case_table():
    f_seq = gaussian_sequences("leakage", TRUTH["leakage"], seed=4)
    df = fit_case(N, f_seq, resamples=50, seed=0)
    assert list(df["model"]) == list(MODELS)
    assert {"model", "selected", "eps", "eps_ci_low", "eps_ci_high", "A", "A_ci_low", "A_ci_high", "alpha", "gamma",
            "B", "aic", "n_sequences", "resamples"} <= set(df.columns)
    assert df["selected"].sum() == 1 and df.loc[df["selected"], "model"].item() == "leakage_spam"
    row = df.set_index("model")
    assert np.isnan(row.loc["standard", "gamma"]) and np.isnan(row.loc["standard_spam", "gamma"])
    assert row.loc["standard", "B"] == pytest.approx(1 - row.loc["standard", "A"])
    assert row.loc["leakage", "B"] == 0.5
    assert (row["gamma"].dropna() <= row["alpha"][row["gamma"].notna()]).all()
    assert (df["eps_ci_low"] <= df["eps"]).all() and (df["eps"] <= df["eps_ci_high"]).all()
    assert (df["n_sequences"] == 40).all() and (df["resamples"] == 50).all()
    assert row.loc["leakage_spam", "eps_ci_low"] < 0.05 < row.loc["leakage_spam", "eps_ci_high"]


def test_fit_case_noiseless_sequences_floor_the_sem():
    f_seq = np.tile(MODELS["standard_spam"].value(N, np.array(TRUTH["standard_spam"])), (10, 1))
    df = fit_case(N, f_seq, resamples=20, seed=0).set_index("model")
    assert df.loc["standard_spam", "selected"]
    eps = df.loc["standard_spam", ["eps_ci_low", "eps", "eps_ci_high"]].to_numpy(float)
    assert eps == pytest.approx(0.004, rel=1e-6)


def test_linear_extrapolation_exact_line_uses_the_shortest_steps():
    rng = np.random.default_rng(0)
    ts = rng.permutation(np.linspace(20, 200, 14))
    eps = -6e-4 + 2e-5 * ts + np.where(ts > 150, 1e-2, 0.0)  # the 4 longest steps are off the line
    half = np.full(ts.size, 9e-4)
    out = linear_extrapolation(ts, eps, eps - half, eps + half, first=10)
    assert out["n_points"] == 10
    assert out["slope_per_ns"] == pytest.approx(2e-5, rel=1e-9)
    assert out["intercept"] == pytest.approx(-6e-4, abs=1e-12)
    assert out["intercept_ci_low"] < -6e-4 < out["intercept_ci_high"]
    # unscaled covariance (reduced chi2 = 0 < 1): the t interval of the known errors
    t = np.sort(ts)[:10]
    sigma = 9e-4 / stats.norm.ppf(0.975)
    se = sigma * np.sqrt(np.sum(t**2) / (t.size * np.sum(t**2) - np.sum(t) ** 2))
    assert out["intercept_ci_high"] - out["intercept"] == pytest.approx(stats.t.ppf(0.975, 8) * se, rel=1e-9)


@pytest.mark.parametrize("understated", [1.0, 5.0])
def test_linear_extrapolation_interval_coverage(understated):
    """Coverage of the intercept interval, also when the EPS intervals understate the scatter 5 x (chi2 scaling)."""
    rng = np.random.default_rng(11)
    ts = np.linspace(20, 110, 10)
    sigma = np.linspace(1e-4, 3e-4, 10)
    hits = []
    for _ in range(300):
        eps = -7e-4 + 1e-5 * ts + understated * sigma * rng.standard_normal(ts.size)
        out = linear_extrapolation(ts, eps, eps - Z95 * sigma, eps + Z95 * sigma)
        hits.append(out["intercept_ci_low"] < -7e-4 < out["intercept_ci_high"])
    assert 0.9 < np.mean(hits) <= 0.99


@pytest.mark.parametrize("p0", [0.0, 0.02])
def test_leakage_rates_recover_markov_chain(p0):
    leak, seep = 2e-3, 8e-3
    n = np.arange(0, 400, 8.0)
    p2 = np.empty(n.size)
    p, k = p0, 0
    for i, target in enumerate(n):  # iterate the chain step by step
        while k < target:
            p, k = p * (1 - seep) + (1 - p) * leak, k + 1
        p2[i] = p
    out = leakage_rates(n, p2)
    assert out["leakage_per_step"] == pytest.approx(leak, rel=1e-6)
    assert out["seepage_per_step"] == pytest.approx(seep, rel=1e-6)
    assert out["p2_inf"] == pytest.approx(leak / (leak + seep), rel=1e-6)


def test_leakage_rates_exponential_form_and_no_leakage():
    n = np.arange(0, 300, 5.0)
    leak, seep = 1e-3, 4e-3
    p2 = leak / (leak + seep) * (1 - np.exp(-(leak + seep) * n))
    out = leakage_rates(n, p2)
    assert out["leakage_per_step"] == pytest.approx(leak, rel=5e-3)  # first order in L + S
    assert out["seepage_per_step"] == pytest.approx(seep, rel=5e-3)
    for flat in (np.zeros(n.size), np.full(n.size, 1e-14)):
        assert leakage_rates(n, flat) == {"leakage_per_step": 0.0, "seepage_per_step": 0.0,
                                          "p2_inf": pytest.approx(flat.mean())}
