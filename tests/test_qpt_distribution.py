"""The QPT protocol repeated (issue 19, §4) and the budget's new variants, on three levels, few sequences, short idles."""

import numpy as np
import pandas as pd
import pytest

from wahwah.analysis.qpt import exact_transfer_matrix, f_gate
from wahwah.analysis.qpt_budget import budget_table, components
from wahwah.analysis.qpt_distribution import GRID_MEAN, repeat_fidelities, summarise, with_differences
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.qpt import PREPARATIONS, PRE_ROTATIONS, QaTrain, ideal_unitary
from wahwah.experiments.qpt_budget import (budget_channels, flux_levels, level2_dispersion_of, one_over_f_bounds,
                                           variant_system, with_level2_dispersion)
from wahwah.experiments.qpt_distribution import repeat_sequences, rows_of, shot_rng, simulate_repeats
from wahwah.experiments.readout import TransmonPulses
from wahwah.physics.decoherence import Noise, ou_exponents
from wahwah.physics.engine import GateSuperops, open_system
from wahwah.physics.readout import ReadoutModel
from wahwah.physics.superop import frame_phases

from conftest import DEVICE_FILE, DT_NS, OPEN_LEVELS
from test_qpt import ideal_qb_gates
from test_qpt_budget import gate_rows

QPT = {"trains": 2, "randomisations": 2, "tb_ns": 2.0}
BETA = np.array([[1.0, 0.3, -0.2], [0.1, 0.8, 0.5]])
PREPS = [ideal_unitary(s) for s in PREPARATIONS.values()]
ROTS = [ideal_unitary(s) for s in PRE_ROTATIONS.values()]


@pytest.fixture(scope="module")
def ideal_chain(device):
    """Noise-free Q_b with ideal 01 and 12 pulses, and Q_a 'pulses' that are z rotations of Q_b by 0.4 rad,
    compensated by 0.3 rad only: every driven Q_a pulse leaves 0.1 rad of phase error."""
    zero = {k: Noise(np.inf, np.inf, 0.0, 0.0) for k in ("qa", "qb")}
    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, noise=zero)
    gates = ideal_qb_gates(system)
    z = np.broadcast_to(np.diag(frame_phases(3, 0.4)), (1, 9, 9))
    fake = GateSuperops("qa", 16.0, {"qb": z}, {"qb": 0.0}, {}, {})
    seqs = repeat_sequences(QPT, 16.0, 200.0, 11, 1)
    train = QaTrain(seqs, fake, fake, {"pi": 0.0, "pi/2": 0.0}, {"pi": 0.3, "pi/2": 0.3}, 2.0)
    return system, TransmonPulses("qb", gates, {k: 0.0 for k in gates}), train


def distribution(system, pulses, train, shots, sigma, repeats=3, t_idle=(0.0, 90.0, 180.0)):
    """The stage's table (with_differences) of ``repeats`` repeats: true idling (read out twice as often, as the
    stage does) and the Q_a scenario."""
    t = np.array(t_idle)
    seqs = repeat_sequences(QPT, 16.0, 200.0, 11, repeats)
    readout = ReadoutModel(BETA, sigma)
    rows = []
    for key, tr in ((("true_idle", "none"), None), (("wahwah_rb", "paper"), train)):
        sims = simulate_repeats(system, pulses, t, tr, seqs, repeats, batch=2)
        for r, sim in enumerate(sims * 2 if tr is None else sims):
            pops, chan = sim["populations"], sim["channel_out"]
            if tr is None:
                pops, chan = np.repeat(pops, 4, axis=0), np.repeat(chan, 4, axis=0)
            for f in repeat_fidelities(pops, chan, readout, BETA, shots, shot_rng(5, r, key), PREPS, ROTS,
                                       estimators=("lsq", "exact")):
                rows.append({"scenario": key[0], "parameters": key[1], "repeat": r,
                             "t_idle_us": sim["t_idle_ns"][f.pop("t_index")] / 1e3, **f})
    return with_differences(pd.DataFrame(rows))


def test_without_noise_and_with_infinite_shots_the_estimator_is_the_exact_process(ideal_chain):
    """No decoherence, no readout noise, 10^12 shots: least squares returns each repeat's exact process, and the
    repeats differ only because their Q_a sequences drive different numbers of pulses (0.1 rad error each)."""
    system, pulses, train = ideal_chain
    d = distribution(system, pulses, train, shots=10**12, sigma=0.0)
    piv = d.pivot_table(index=["scenario", "repeat", "t_idle_us"], columns="estimator", values="dF_gate_vs_idle")
    np.testing.assert_allclose(piv.lsq, piv.exact, atol=1e-5)
    idle = d[d.scenario == "true_idle"]
    np.testing.assert_allclose(idle.F_gate, 1.0, atol=1e-5)  # nothing happens to an idle, noiseless Q_b
    ww = d[(d.scenario == "wahwah_rb") & (d.estimator == "exact") & (d.t_idle_us > 0.1)]
    assert (ww.dF_gate_vs_idle < -1e-4).all()  # the uncompensated phase costs fidelity
    assert ww.dF_gate_vs_idle.std() > 1e-5  # and differs between repeats (fresh sequences)
    # the exact process of a repeat: F_gate of the mean transfer matrix over its sequences, recomputed
    seqs = repeat_sequences(QPT, 16.0, 200.0, 11, 3)
    sim = simulate_repeats(system, pulses, np.array([0.0, 90.0, 180.0]), train, seqs, 3)[1]
    r = exact_transfer_matrix(sim["channel_out"][:, 2]).mean(axis=0)
    got = ww[(ww.repeat == 1) & np.isclose(ww.t_idle_us, 0.18)].F_gate.iloc[0]
    assert got == pytest.approx(f_gate(r), abs=1e-12)


def test_collapses_to_the_exact_value_when_the_sequences_do_not_matter(ideal_chain):
    """Exactly compensated z 'pulses': every repeat's process is the identity, so with infinite shots the whole
    distribution of dF sits at 0 (its percentile there is 50, ties counted half) and inside the null."""
    system, pulses, train = ideal_chain
    exact_comp = QaTrain(train.sequences, train.pi, train.half, train.own, {"pi": 0.4, "pi/2": 0.4}, 2.0)
    d = distribution(system, pulses, exact_comp, shots=10**12, sigma=0.0, repeats=4)
    np.testing.assert_allclose(d.dF_gate_vs_idle, 0.0, atol=1e-5)
    s = summarise(d[d.estimator == "exact"]).set_index("t_idle_us")
    assert s.loc[GRID_MEAN, "sampling_percentile"] == pytest.approx(50.0)
    assert bool(s.loc[GRID_MEAN, "paper_inside_central_95"])


def test_shot_noise_spreads_the_estimate_and_the_null_sees_it(ideal_chain):
    """Finite shots and readout noise: the least-squares dF scatters around the exact one, the null of two
    independent true-idling readouts is centred on 0 with a spread of the same order."""
    system, pulses, train = ideal_chain
    d = distribution(system, pulses, train, shots=200, sigma=0.5, repeats=3)
    lsq = d[(d.estimator == "lsq") & (d.scenario == "wahwah_rb") & (d.t_idle_us > 0)]
    ex = d[(d.estimator == "exact") & (d.scenario == "wahwah_rb") & (d.t_idle_us > 0)]
    diff = lsq.dF_gate_vs_idle.to_numpy() - ex.dF_gate_vs_idle.to_numpy()
    assert 1e-4 < np.abs(diff).max() < 0.05
    s = summarise(d)
    row = s[(s.estimator == "lsq") & (s.t_idle_us == GRID_MEAN)].iloc[0]
    assert row.null_pairs == 3  # 3 repeats: true idling read out in 6, three pairs
    assert abs(row.null_q025) < 0.05 and abs(row.null_q975) < 0.05 and row.null_sd > 1e-5


def test_same_seed_same_repeats_and_fresh_seeds_differ():
    a, b = repeat_sequences(QPT, 16.0, 300.0, 7, 3), repeat_sequences(QPT, 16.0, 300.0, 7, 3)
    c = repeat_sequences(QPT, 16.0, 300.0, 8, 3)
    np.testing.assert_array_equal(a.half_phase, b.half_phase)
    np.testing.assert_array_equal(a.pauli_code, b.pauli_code)
    assert not np.array_equal(a.half_phase, c.half_phase)
    first, second = rows_of(a, 0, 4), rows_of(a, 4, 8)  # two repeats of the same seed differ too
    assert not np.array_equal(first.half_phase, second.half_phase)
    assert a.n_sequences == 3 * QPT["trains"] * QPT["randomisations"]
    x = shot_rng(7, 1, ("wahwah_rb", "paper")).random(4)
    np.testing.assert_array_equal(x, shot_rng(7, 1, ("wahwah_rb", "paper")).random(4))
    assert not np.array_equal(x, shot_rng(7, 2, ("wahwah_rb", "paper")).random(4))
    assert not np.array_equal(x, shot_rng(7, 1, ("true_idle", "none")).random(4))


def test_level2_dispersion_from_the_bias_points_and_its_dephasing(device):
    """kappa from Table S1's three Q_b bias points (-346, -349, -350 MHz at 6.750, 6.636, 6.616 GHz) is +0.029;
    with it the white dephasing of rho_12 and rho_02 scales as (1 + kappa)^2 and (2 + kappa)^2, rho_01 unchanged."""
    kappa = level2_dispersion_of(load_device_file(str(DEVICE_FILE), {}))
    assert kappa == pytest.approx(0.0286, abs=5e-4)
    np.testing.assert_allclose(flux_levels(4, 0.5), [0, 1, 2.5, 4.5])
    white = {"qa": Noise(np.inf, np.inf, 0.0, 0.0), "qb": Noise(np.inf, np.inf, 1e-3, 0.0)}
    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, noise=white)
    for k in (0.0, 0.3):
        l0 = with_level2_dispersion(system, "qb", k).open_transmon("qb", "qb").l0[0]
        d = OPEN_LEVELS
        rate = {(i, j): -np.real(l0[i + d * j, i + d * j]) for i, j in ((0, 1), (1, 2), (0, 2))}
        assert rate[(0, 1)] == pytest.approx(1e-3)
        assert rate[(1, 2)] == pytest.approx(1e-3 * (1 + k) ** 2)
        assert rate[(0, 2)] == pytest.approx(1e-3 * (2 + k) ** 2)
    plain, k0 = system.inputs("qb", "qa"), with_level2_dispersion(system, "qb", 0.0).inputs("qb", "qa")
    assert plain == k0 and "level2_flux_dispersion" in with_level2_dispersion(system, "qb", 0.1).inputs("qb", "qa")


def test_one_over_f_bounds_keep_table_s2(device):
    """Both ends reproduce T2Ramsey and T2echo exactly; low is quasi-static, high has no white dephasing, and the
    fitted correlation time (1.03 us) lies between them in amplitude."""
    qb = device.transmons["qb"]
    low, high = one_over_f_bounds(qb)
    assert low.tau_c_ns is None and high.gamma_phi == 0.0
    t1 = 1e3 * qb.T1_us
    for t, which in ((1e3 * qb.T2_ramsey_us, 0), (1e3 * qb.T2_echo_us, 1)):
        assert np.exp(-t / (2 * t1) - high.sigma**2 * ou_exponents(t, high.tau_c_ns)[which]) == pytest.approx(np.exp(-1))
    fitted = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, correlation_time_us={"qb": 1.026}).noise["qb"]
    assert low.sigma < fitted.sigma < high.sigma
    assert 0.8e3 < high.tau_c_ns < 1.026e3


@pytest.fixture(scope="module")
def wahwah_budget(device, pulses):
    """Table S3's Wah-Wah on Q_a, Q_b with a 1 us-correlated 1/f part (5 telegraph members): the new variants."""
    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, correlation_time_us={"qb": 1.026},
                         telegraph_states=5)
    seqs = repeat_sequences(QPT, 16.0, 300.0, 3, 1)
    cases = {("true_idle", "none"): None, ("wahwah_rb", "test"): gate_rows(system, pulses, "wahwah")}
    variants = ["full", "qb_level2_flux_dispersion", "one_over_f_amplitude_low", "one_over_f_amplitude_high"]
    channels = budget_channels(system, cases, seqs, np.array([270.0]), 16.0, 2.0, variants, t_max_us=1.0,
                               quadrature_tol=1e-3, level2_dispersion=0.0286)
    return budget_table(channels, 16.0)


def test_budget_variants_move_the_wahwah_shortfall_as_documented(wahwah_budget):
    """Quasi-static 1/f (the low end) holds delta off for the whole idle: more Q_b leakage under Wah-Wah than the
    fitted model; the high end (faster noise) less. |2b>'s own flux dispersion (kappa = 0.029) moves it by far
    less than either."""
    ww = wahwah_budget[wahwah_budget.scenario == "wahwah_rb"].set_index("variant")
    full = ww.loc["full"]
    assert full.shortfall > 1e-3
    assert ww.loc["one_over_f_amplitude_low"].shortfall > full.shortfall > ww.loc["one_over_f_amplitude_high"].shortfall
    assert ww.loc["one_over_f_amplitude_low"].leakage_shortfall > full.leakage_shortfall
    level2 = abs(ww.loc["qb_level2_flux_dispersion"].shortfall - full.shortfall)
    assert level2 < 0.2 * abs(ww.loc["one_over_f_amplitude_low"].shortfall - full.shortfall)
    parts = components(wahwah_budget).iloc[0]
    assert parts["1/f amplitude, low end"] > 0 > parts["1/f amplitude, high end"]


def test_variant_systems_of_the_new_variants(device):
    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, correlation_time_us={"qb": 1.026},
                         telegraph_states=5)
    low = variant_system(system, "one_over_f_amplitude_low", 1.0, 1e-3)
    high = variant_system(system, "one_over_f_amplitude_high", 1.0, 1e-3)
    assert low.jumps["qb"] is None and high.jumps["qb"] is not None and len(high.weights["qb"]) == 5
    assert low.noise["qa"] == system.noise["qa"] == high.noise["qa"]
    lev = variant_system(system, "qb_level2_flux_dispersion", 1.0, 1e-3, 0.03)
    assert lev.level2 == {"qb": 0.03} and lev.noise == system.noise


@pytest.mark.parametrize("change, key, words", [
    ({"qpt": {"distribution": {"repeats": 1}}}, "qpt.distribution.repeats", "must be >= 2"),
    ({"qpt": {"distribution": {"tg_ns": 18}}}, "qpt.distribution.tg_ns", "is not one of qpt.gate_times_ns"),
    ({"qpt": {"distribution": {"t_idle_us": [5.0]}}}, "qpt.distribution.t_idle_us[0]", "outlasts"),
    ({"qpt": {"budget": {"level2_flux_dispersion": 3.0}}}, "qpt.budget.level2_flux_dispersion", ""),
])
def test_bad_settings_stop_with_one_line_naming_the_key(tmp_path, change, key, words):
    from wahwah.config.configtools import ConfigError
    from test_config_validation import run_with

    with pytest.raises(ConfigError) as err:
        run_with(tmp_path, change)
    message = str(err.value)
    assert "\n" not in message and "user.yaml" in message and f"'{key}'" in message and words in message
