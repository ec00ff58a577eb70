"""Anatomy of the alternating-DRAG error (issue 19, §3): per-pulse leakage, Fig. 2's train, the split of the exact EPS,
the virtual-Z schemes and the spread over sequences, on three levels."""

import numpy as np
import pytest

from wahwah.analysis import anatomy as an
from wahwah.analysis import leakage_rates as lr
from wahwah.config.configtools import ConfigError
from wahwah.experiments.anatomy import crossed_rb, take
from wahwah.experiments.rb import Case, PulsePair, simulate_rb
from wahwah.experiments.rb_sequences import draw_sequences, seed_for
from wahwah.experiments.strobe import population_traces
from wahwah.physics.engine import gate_superops, noiseless, open_system
from wahwah.physics.model import driven_transmon

from conftest import DT_NS, OPEN_LEVELS
from test_config_validation import run_with

CASE = Case("alternating", (("qa", "drag", "paper"), ("qb", "drag", "paper")))
TG, TB = 16.0, 20.0


def _pairs(system, pulses):
    sops = {key: gate_superops(system, *p) for key, p in pulses.items() if key[1] == "drag"}
    return {c: PulsePair(sops[(c, "drag", "pi")], sops[(c, "drag", "pi/2")]) for c in ("qa", "qb")}


@pytest.fixture(scope="module")
def leaky(device, pulses):
    """Q_a and Q_b DRAG at 16 ns on three levels with decoherence, and the same without it."""
    system = open_system(device, OPEN_LEVELS, DT_NS, 2.0, 1e-3)
    closed = noiseless(system)
    return system, _pairs(system, pulses), closed, _pairs(closed, pulses)


def test_no_coupling_to_the_leakage_transition_means_no_leakage(device, pulses, leaky):
    system, pairs, *_ = leaky
    rows = an.pulse_rows(lr.Channels(system, "qb", pairs, {}), "qa")
    l1 = {(r["theta"], r["axis"], r["sign"]): r["value"] for r in rows if r["quantity"] == "L1"}
    for theta in an.THETAS:  # a drive phase is a frame rotation: every axis and sign leaks alike
        values = [v for k, v in l1.items() if k[0] == theta]
        assert max(values) - min(values) < 1e-12 and min(values) > 0.02  # DRAG at 16 ns leaks Q_b
    cut = an.without_leakage_coupling(system, "qa", "qb")
    ch = lr.Channels(cut, "qb", _pairs(cut, pulses), {})
    assert all(abs(r["value"]) < 1e-12 for r in an.pulse_rows(ch, "qa") if r["quantity"] in ("L1", "P2_from_1"))
    grid = an.phase_grid(8)
    assert np.abs(an.train_leakage(ch, "qa", "pi", grid, 4, 2.0, an.fig2_state(OPEN_LEVELS))).max() < 1e-12
    # Q_a's own couplings are untouched
    assert cut.device.couplings["qa"]["qa"] == system.device.couplings["qa"]["qa"]


def test_train_matches_the_stroboscopic_stage_and_its_phase_average_is_exact(device, pulses, leaky):
    """Fig. 2's protocol from the engine's superoperators (qubit frames, carriers' offsets) against the closed-system
    propagation of the strobe stage (Q_a's carrier frame), at the paper's phase and over phi."""
    _, _, closed, pairs = leaky
    ch = lr.Channels(closed, "qb", pairs, {})
    shape, amplitude, _ = pulses[("qa", "drag", "pi")]
    op = driven_transmon(device, "qb", "qa", OPEN_LEVELS)
    for phi_deg in (237.0, 100.0):
        _, pops = population_traces(op, shape, amplitude, np.deg2rad(phi_deg), 4, 2.0, DT_NS,
                                    np.array([1, 1j, 0]) / np.sqrt(2))
        ours = an.train_leakage(ch, "qa", "pi", np.deg2rad([phi_deg]), 4, 2.0, an.fig2_state(OPEN_LEVELS))[0]
        assert ours == pytest.approx(pops[-1, 2], abs=2e-6)
    assert ours > 0.01
    coarse, _ = an.train_rows(ch, "qa", 4, 2.0, 36, {"pi": 237.0, "pi/2": 319.0})
    mean = next(r["value"] for r in coarse if r["quantity"] == "P2_per_pulse_phase_mean" and r["theta"] == "pi"
                and r["state"] == "qubit_average")
    fine = an.train_leakage(ch, "qa", "pi", an.phase_grid(720), 4, 2.0, an.qubit_average(OPEN_LEVELS)).mean() / 4
    assert mean == pytest.approx(fine, rel=1e-6)
    peak = next(r["value"] for r in coarse if r["quantity"] == "P2_per_pulse_phase_max" and r["theta"] == "pi"
                and r["state"] == "qubit_average")
    assert peak > 2 * mean  # the phase matters: a train at its worst phase leaks far more than on average


def test_recompensated_channels_equal_fresh_ones(leaky):
    system, pairs, *_ = leaky
    comp = {("qb", "qa", "pi"): 0.3, ("qb", "qa", "pi/2"): 0.15, ("qa", "qb", "pi"): -0.05}
    ch = lr.Channels(system, "qb", pairs, comp)
    before = an.step_of(ch, CASE.carriers, "experiment", TG, TB)["eps_exact"]
    other = an.with_spectator_phases(comp, "qb", "qa", [0.9, 0.4])
    reused = an.step_of(an.recompensated(ch, other), CASE.carriers, "experiment", TG, TB)
    fresh = an.step_of(lr.Channels(system, "qb", pairs, other), CASE.carriers, "experiment", TG, TB)
    for k in ("eps_exact", "L1", "subspace_error"):
        assert reused[k] == pytest.approx(fresh[k], abs=1e-12)
    assert abs(reused["eps_exact"] - before) > 1e-3  # the virtual Z matters


def test_split_adds_up_and_the_best_constant_phase_beats_the_echo_one(device, pulses, leaky):
    system, pairs, closed, closed_pairs = leaky
    echo = {("qb", "qa", "pi"): 0.9, ("qb", "qa", "pi/2"): 0.45}  # near but not at the optimum
    full = lr.Channels(system, "qb", pairs, echo)
    shut = lr.Channels(closed, "qb", closed_pairs, echo)
    exact = [an.induced_phase(shut, "qa", th) for th in an.THETAS]
    best_closed, eps_closed, _ = an.best_constant_phase(shut, "qa", CASE.carriers, "experiment", TG, TB, exact,
                                                        np.deg2rad(20), 3, 15)
    # the search starts at the exact closed-system phases and ends near them, no worse
    at_exact = an.step_of(an.recompensated(shut, an.with_spectator_phases(echo, "qb", "qa", exact)), CASE.carriers,
                          "experiment", TG, TB)["eps_exact"]
    assert eps_closed <= at_exact and np.allclose(best_closed, exact, atol=np.deg2rad(5))
    best, eps_best, _ = an.best_constant_phase(full, "qa", CASE.carriers, "experiment", TG, TB, best_closed, 0.0, 1, 4)
    eps = {"full": an.step_of(full, CASE.carriers, "experiment", TG, TB)["eps_exact"],
           "closed": an.step_of(shut, CASE.carriers, "experiment", TG, TB)["eps_exact"], "closed_best_phase": eps_closed}
    assert eps_best <= eps["full"]
    cut = an.without_leakage_coupling(closed, "qa", "qb")
    nl = lr.Channels(cut, "qb", _pairs(cut, pulses), {})
    nl = an.recompensated(nl, an.with_spectator_phases({}, "qb", "qa", [an.induced_phase(nl, "qa", th)
                                                                       for th in an.THETAS]))
    eps["closed_no_leakage"] = an.step_of(nl, CASE.carriers, "experiment", TG, TB)["eps_exact"]
    parts = {r["quantity"]: r["value"] for r in an.split_rows(eps)}
    assert sum(v for k, v in parts.items() if k != "eps_total") == pytest.approx(parts["eps_total"], abs=1e-14)
    assert parts["eps_total"] == pytest.approx(eps["full"])
    assert parts["eps_induced_phase"] > 0 and parts["eps_decoherence"] > 0
    assert parts["eps_leakage"] > max(parts["eps_decoherence"], parts["eps_induced_phase"], parts["eps_remainder"])


def test_crossed_sequences_pair_every_qa_with_every_qb_and_average_to_the_exact_decay(leaky):
    system, pairs, *_ = leaky
    n_max = 12
    seqs = {k: draw_sequences(k, "experiment", n_max, 12, 1, seed_for(3, k, "experiment")) for k in ("qa", "qb")}
    comp = {("qb", "qa", "pi"): 0.9, ("qb", "qa", "pi/2"): 0.45}
    pulses = {d: pairs[d[0]] for d in CASE.drives}
    span = (2 * n_max + 1.5) * (TG + TB)
    n, f, p2 = crossed_rb(system, CASE, "qb", pulses, seqs, comp, TG, TB, span, n_max + 1, 12, 12)
    assert f.shape == (12, 12, n_max + 1)
    # one pairing played alone is the same
    i, j = 4, 9
    one = simulate_rb(system, {"qa": take(seqs["qa"], np.array([i])), "qb": take(seqs["qb"], np.array([j]))},
                      pairs, TB, n, comp, order=CASE.carriers, transmons=("qb",))
    np.testing.assert_allclose(one.fidelity("qb")[0], f[i, j], atol=1e-12)
    # the grand mean against the averaged channel's expected decay, within its sampling error
    model = an.case_model(lr.Channels(system, "qb", pairs, comp), CASE.carriers, "experiment", TG, TB)
    _, decay = lr.case_quantities(model, n_max)
    rows, cols = f.mean(axis=1), f.mean(axis=0)
    se = np.sqrt(rows.var(axis=0, ddof=1) / 12 + cols.var(axis=0, ddof=1) / 12 + f.var(axis=(0, 1)) / 144)
    assert np.all(np.abs(f.mean(axis=(0, 1)) - decay["fidelity"]) < 4 * se + 1e-9)
    assert f[:, :, -1].std() > 0.02  # a real spread over sequences


def test_variance_shares_and_sequence_features():
    rng = np.random.default_rng(1)
    a, b = rng.normal(0, 2, 6), rng.normal(0, 1, 5)
    shares = an.variance_shares(a[:, None] + b[None, :])
    assert shares["share_pairing"] == pytest.approx(0.0, abs=1e-12)
    assert sum(shares.values()) == pytest.approx(1.0)
    assert shares["share_qa_sequence"] == pytest.approx(5 * ((a - a.mean()) ** 2).sum()
                                                        / (5 * ((a - a.mean()) ** 2).sum()
                                                           + 6 * ((b - b.mean()) ** 2).sum()))
    seqs = draw_sequences("qa", "experiment", 6, 2, 2, 11)
    feats = an.sequence_features(seqs, 6)
    n_pulses = feats["n_pi"] + 6  # every step k >= 1 has one pi/2
    assert np.allclose(sum(feats[f"n_{a}{s}"] for a in "xy" for s in "+-"), n_pulses)
    assert np.allclose(sum(feats[f"dphi_{q}"] for q in (0, 90, 180, 270)), 1.0)
    assert np.allclose(feats["n_pi"], (seqs.pauli_code[:, :7] == 1).sum(axis=1))


@pytest.mark.parametrize("change, key, message", [
    ({"protocol": {"anatomy": {"phases": 2}}}, "protocol.anatomy.phases", "must be >= 4"),
    ({"protocol": {"anatomy": {"crossed": {"qa_sequences": 1}}}}, "protocol.anatomy.crossed.qa_sequences",
     "must be >= 2"),
    ({"protocol": {"anatomy": {"phase_search": {"span_deg": 0}}}}, "protocol.anatomy.phase_search.span_deg", "> 0"),
    ({"protocol": {"anatomy": {"grid": 5}}}, "protocol.anatomy.grid", "allowed keys"),
])
def test_bad_anatomy_settings_stop_the_run(tmp_path, change, key, message):
    with pytest.raises(ConfigError) as err:
        run_with(tmp_path, change)
    text = str(err.value)
    assert "user.yaml" in text and key in text and message in text and "\n" not in text
