"""The paper's RB protocol repeated (issue 19, §2): fresh draws, readout, the estimator's distribution, bad input."""

import numpy as np
import pandas as pd
import pytest

from wahwah.analysis import leakage_rates as lr
from wahwah.analysis.protocol import fit_repeats, percentile_of, summarise
from wahwah.config.configtools import ConfigError
from wahwah.experiments.protocol import PROTOCOL_CASES, protocol_case, read_out, repeated_sequences, run_protocol
from wahwah.experiments.rb import ideal_pairs, simulate_rb
from wahwah.experiments.rb_sequences import draw_sequences
from wahwah.physics.decoherence import Noise
from wahwah.physics.engine import open_system
from wahwah.report.scorecard import with_sampling

from conftest import DT_NS, OPEN_LEVELS
from test_config_validation import run_with

RB = {"span_us": 2.0, "trains": 5, "randomisations": 8, "data_points": 12}


def test_every_repeat_draws_new_sequences_reproducibly():
    a = repeated_sequences("qb", "experiment", 20, 5, 8, 19, 3)
    b = repeated_sequences("qb", "experiment", 20, 5, 8, 19, 3)
    assert a.n_sequences == 120
    np.testing.assert_array_equal(a.pauli_phase, b.pauli_phase)
    blocks = a.half_phase.reshape(3, 40, -1)
    assert not np.array_equal(blocks[0], blocks[1])  # fresh trains per repeat
    first = draw_sequences("qb", "experiment", 20, 5, 8, int(np.random.SeedSequence([19, 0, 1, 0]).generate_state(1)[0]))
    np.testing.assert_array_equal(blocks[0], first.half_phase)  # a repeat is the stage's draw with its own seed


def test_readout_is_binomial_around_the_true_fidelity():
    rng = np.random.default_rng(1)
    f = np.full((2000,), 0.8)
    m = read_out(f, 500, rng)
    assert m.mean() == pytest.approx(0.8, abs=3 * np.sqrt(0.16 / 500 / 2000))
    assert m.std() == pytest.approx(np.sqrt(0.16 / 500), rel=0.1)
    assert np.all((m * 500) == np.round(m * 500))


def test_cases_are_the_stages_cases():
    for name, (target, paper, estimator) in PROTOCOL_CASES.items():
        case, t = protocol_case(name, "calibrated")
        assert t == target and estimator in ("standard", "leakage") and 0 < paper < 0.1
        assert case.carriers == (("qa", "qb") if "alternating" in name else (target,))
    assert protocol_case("qb_alternating_wahwah_optimised", "calibrated")[0].drives[0] == ("qa", "wahwah", "optimised")


@pytest.fixture(scope="module")
def dephasing(device):
    noise = {k: Noise(np.inf, np.inf, 1 / 4000.0, 0.0) for k in ("qa", "qb")}
    return open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4, noise=noise)


def test_repeats_scatter_around_the_exact_eps(dephasing):
    """Ideal gates, white dephasing: 12 virtual experiments of 40 sequences (1000 shots); the paper's form is
    biased low (its forced F(0) = 1 against F(1) = F(0)), its spread is the sampling error of 5 trains."""
    tg, tb = 16.0, 2.0
    case, target = protocol_case("qb_standard", "calibrated")
    pairs = {("qb", "drag", "calibrated"): ideal_pairs(dephasing, tg)["qb"]}
    n, f = run_protocol(dephasing, case, target, pairs, {}, "experiment", tg, tb, RB, 12, 7)
    assert f.shape == (12, 40, len(n))
    # the batched repeats are the engine's own: one repeat simulated alone is identical
    one = repeated_sequences("qb", "experiment", int(n.max()), 5, 8, 7, 1)
    alone = simulate_rb(dephasing, {"qb": one}, {"qb": pairs[("qb", "drag", "calibrated")]}, tb, n).fidelity("qb")
    np.testing.assert_allclose(f[0], alone, atol=1e-12)
    model = lr.CaseModel(lr.Channels(dephasing, "qb", {"qb": pairs[("qb", "drag", "calibrated")]}, {}), ("qb",),
                         "experiment", tg, tb)
    exact = lr.case_quantities(model, int(n.max()))[0]
    fits = fit_repeats(n, read_out(f, 1000, np.random.default_rng(3)), ["standard", "leakage"], 20, 1, exact)
    assert fits.converged.all() and len(fits) == 24
    std = fits[fits.model == "standard"].eps
    assert std.std() > 0  # repeats differ
    assert abs(std.median() - exact["eps_exact"]) < 4 * std.std() + 0.1 * exact["eps_exact"]
    dist = fits.assign(case="qb_standard", paper_eps=0.004, eps_exact=exact["eps_exact"], paper_estimator="standard")
    summary = summarise(dist, ["case"])
    row = summary[summary.model == "standard"].iloc[0]
    assert row.paper_estimator and row.repeats == 12
    assert row.sampling_percentile == pytest.approx(percentile_of(std, 0.004))
    assert row.bias == pytest.approx(std.mean() - exact["eps_exact"])
    assert 0 <= row.coverage <= 1


def test_percentile_counts_ties_half():
    assert percentile_of(np.array([1.0, 2.0, 3.0, 4.0]), 2.0) == pytest.approx(37.5)
    assert percentile_of(np.array([1.0, 2.0]), 10.0) == 100.0


def test_scorecard_rows_get_the_sampling_percentile():
    rows = pd.DataFrame({"quantity": ["alternating-RB EPS of Qb with Qa DRAG, tg = 16 ns (shortest t_s = 72 ns)",
                                      "minimal standard-RB EPS, Qb DRAG, tg = 16 ns (t_s = 36 ns)",
                                      "minimal standard-RB EPS, Qb DRAG, tg = 20 ns (t_s = 44 ns)",
                                      "minimal standard-RB EPS, Qa DRAG, tg = 16 ns (t_s = 52 ns)"]})
    summary = pd.DataFrame({"case": ["qb_alternating_drag", "qb_alternating_drag", "qb_standard", "qa_standard"],
                            "model": ["leakage", "standard", "standard", "standard"],
                            "paper_estimator": [True, False, True, True], "ts_ns": [72.0, 72.0, 36.0, 36.0],
                            "pauli_set": "experiment", "shots": 1000, "sampling_percentile": [0.5, 40.0, 60.0, 50.0]})
    out = with_sampling(rows, summary, 16.0)
    assert out.sampling_percentile.iloc[0] == 0.5 and out.sampling_verdict.iloc[0] == "inconsistent"
    assert out.sampling_percentile.iloc[1] == 60.0 and out.sampling_verdict.iloc[1] == "consistent"
    assert np.isnan(out.sampling_percentile.iloc[2])
    assert np.isnan(out.sampling_percentile.iloc[3])  # the minimum sits at another t_s than the protocol's


@pytest.mark.parametrize("change, key, message", [
    ({"protocol": {"repeats": 1}}, "protocol.repeats", "must be >= 2"),
    ({"protocol": {"shots": [0]}}, "protocol.shots[0]", "must be >= 1"),
    ({"protocol": {"pauli_sets": ["clifford"]}}, "protocol.pauli_sets[0]", "allowed values"),
    ({"protocol": {"cases": ["qb_simultaneous"]}}, "protocol.cases[0]", "allowed values"),
    ({"protocol": {"full": {"repeats": 0}}}, "protocol.full.repeats", "must be >= 2"),
    ({"rb": {"wahwah_parameters": ["paper"]}, "protocol": {"cases": ["qb_alternating_wahwah_optimised"]}},
     "protocol.cases[0]", "rb.wahwah_parameters"),
    ({"protocol": {"full": {"models": ["calibrated"]}}}, "protocol.full.models", "lacks the run's own model"),
    ({"protocol": {"full": {"models": ["supplement", "posterior"]}}}, "protocol.full.models[1]", "allowed values"),
    ({"protocol": {"cases": ["qb_alternating_wahwah_optimised"]}}, "protocol.cases[0]", "no posterior-mean gate set"),
])
def test_bad_protocol_settings_stop_the_run(tmp_path, change, key, message):
    with pytest.raises(ConfigError) as err:
        run_with(tmp_path, change)
    text = str(err.value)
    assert "user.yaml" in text and key in text and message in text
    assert "\n" not in text


@pytest.mark.parametrize("change, message", [
    ({"inference": {"enabled": False}}, "needs the inference stage (inference.enabled: true)"),
    ({"rb": {"drag_parameters": "paper"}}, "needs rb.drag_parameters: calibrated"),
])
def test_the_posterior_mean_study_needs_what_it_recalibrates(tmp_path, change, message):
    """config.yaml lists the calibrated model; a user file that takes away what it needs is named by the key."""
    with pytest.raises(ConfigError) as err:
        run_with(tmp_path, change)
    text = str(err.value)
    assert "config.yaml: key 'protocol.full.models'" in text and message in text and "allowed: [supplement]" in text
