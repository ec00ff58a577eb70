"""Randomized benchmarking at pulse level (issue 8): sequences, timing, limits, compensation."""

import numpy as np
import pytest

from wahwah.analysis.rb import fit_decay
from wahwah.experiments.rb import PulsePair, data_points, ideal_pairs, simulate_rb
from wahwah.experiments.rb_sequences import (IDENTITY, PAULI_SETS, PULSE, VIRTUAL_Z, draw_sequences, n_max_for, phase_of, seed_for, sequences_frame)
from wahwah.physics.decoherence import Noise
from wahwah.experiments.virtualz import AXES, echo_phases, phase_per_pulse
from wahwah.physics.engine import Batch, gate_superops, open_system

from conftest import DT_NS, OPEN_LEVELS

N_MAX = 40


@pytest.fixture(scope="module")
def noiseless(device):
    zero = {k: Noise(np.inf, np.inf, 0.0, 0.0) for k in ("qa", "qb")}
    return open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4, noise=zero)


@pytest.mark.parametrize("pauli_set", list(PAULI_SETS))
def test_ideal_gates_end_every_sequence_in_its_ideal_state(noiseless, pauli_set):
    seqs = {k: draw_sequences(k, pauli_set, N_MAX, 3, 4, seed_for(7, k, pauli_set)) for k in ("qa", "qb")}
    points = np.arange(N_MAX + 1)
    standard = simulate_rb(noiseless, {"qb": seqs["qb"]}, ideal_pairs(noiseless, 16.0), 2.0, points)
    alternating = simulate_rb(noiseless, seqs, ideal_pairs(noiseless, 16.0), 20.0, points, order=("qa", "qb"))
    np.testing.assert_allclose(standard.fidelity("qb"), 1.0, atol=1e-12)
    for k in ("qa", "qb"):
        np.testing.assert_allclose(alternating.fidelity(k), 1.0, atol=1e-12)
    # the ideal final levels are not all the same: the check has teeth
    assert 0.2 < standard.ideal_level["qb"].mean() < 0.8


def test_wrong_recovery_would_fail(noiseless):
    """Flipping the recovery pulses' sign leaves sequences on the wrong pole: F drops to ~0 there."""
    s = draw_sequences("qb", "experiment", 10, 2, 4, 3)
    flipped = type(s)(**{**s.__dict__, "recovery_phase": s.recovery_phase + np.pi})
    r = simulate_rb(noiseless, {"qb": flipped}, ideal_pairs(noiseless, 16.0), 2.0, np.arange(11))
    moved = flipped.recovery_code[:, 1:] == PULSE
    assert moved.any()
    assert np.allclose(r.fidelity("qb")[:, 1:][moved], 0.0, atol=1e-12)


@pytest.mark.parametrize("pauli_set", list(PAULI_SETS))
def test_pauli_sets_have_the_stated_probabilities(pauli_set):
    s = draw_sequences("qa", pauli_set, 400, 1, 100, 11)
    codes, phases = s.pauli_code.ravel(), np.round(s.pauli_phase.ravel(), 6)
    total = codes.size
    for code, axis, sign, prob in PAULI_SETS[pauli_set]:
        hit = (codes == code) & (phases == np.round(phase_of(code, axis, sign), 6)) if code != IDENTITY \
            else codes == IDENTITY
        sigma = np.sqrt(prob * (1 - prob) / total)
        assert abs(hit.mean() - prob) < 5 * sigma, (code, axis, sign)
    halves = s.half_code[:, 1:]
    assert np.all(halves == PULSE)
    assert (s.pauli_code == VIRTUAL_Z).any() == (pauli_set == "corrected")


def test_sequences_are_reproducible_from_the_seed():
    a, b = (draw_sequences("qb", "corrected", 30, 5, 8, 42) for _ in range(2))
    c = draw_sequences("qb", "corrected", 30, 5, 8, 43)
    for name in ("pauli_code", "pauli_phase", "half_phase", "recovery_phase", "ideal_level"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert not np.array_equal(a.pauli_phase, c.pauli_phase)
    assert seed_for(1, "qa", "experiment") != seed_for(1, "qb", "experiment")
    frame = sequences_frame(a)
    assert {"sequence", "position", "gate", "axis", "sign", "role"} <= set(frame.columns)
    assert len(frame[frame.role == "pauli"]) == 40 * 31


def test_trains_are_shared_by_their_randomisations():
    s = draw_sequences("qa", "experiment", 20, 5, 8, 1)
    assert s.n_sequences == 40
    for t in range(5):
        rows = s.half_phase[s.train == t]
        assert np.all(rows == rows[0])
    assert len({tuple(r) for r in s.pauli_phase}) == 40


def test_span_sets_the_number_of_steps():
    assert n_max_for(4000.0, 16.0, 2.0) == 110  # (2 N + 1) 18 ns <= 4 us
    assert (2 * n_max_for(4000.0, 16.0, 2.0) + 1) * 18.0 <= 4000.0 < (2 * 111 + 1) * 18.0


def test_alternating_pulses_sit_centred_in_the_other_transmons_buffers(noiseless, monkeypatch):
    starts = []
    original = Batch.pulse

    def record(self, gate, phase, active=None):
        if self.transmon == "qa":
            starts.append((gate.carrier, self.t))
        return original(self, gate, phase, active)

    monkeypatch.setattr(Batch, "pulse", record)
    seqs = {k: draw_sequences(k, "experiment", 3, 1, 2, 5) for k in ("qa", "qb")}
    tg, tb = 16.0, 24.0
    simulate_rb(noiseless, seqs, ideal_pairs(noiseless, tg), tb, [3], order=("qa", "qb"))
    a = np.array([t for c, t in starts if c == "qa"])
    b = np.array([t for c, t in starts if c == "qb"])
    # the trunk: pulse j of Q_a at j (t_g + t_b), Q_b's centred in the buffer after it
    np.testing.assert_allclose(a[:5], np.arange(5) * (tg + tb))
    np.testing.assert_allclose(b[:5] + tg / 2, a[:5] + tg + tb / 2)
    np.testing.assert_allclose(a[1:5] + tg / 2, b[:4] + tg + tb / 2)


def test_white_noise_rb_matches_the_decoherence_limit(device):
    """Ideal gates with T1 and white dephasing only: EPS = 1 - F_avg(t_s) of the channel over one step."""
    t1, gamma = 20e3, 1.0 / 20e3
    noise = {k: Noise(t1, t1 / 2, gamma, 0.0) for k in ("qa", "qb")}
    system = open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4, noise=noise)
    tg, tb = 16.0, 2.0
    seqs = draw_sequences("qb", "experiment", 110, 5, 8, 9)
    r = simulate_rb(system, {"qb": seqs}, ideal_pairs(system, tg), tb, data_points(110, 25))
    fit = fit_decay(r.n_pi2, r.fidelity("qb").mean(axis=0), "standard_spam")
    ts = 2 * (tg + tb)
    t2 = 1 / (1 / (2 * t1) + gamma)
    limit = 0.5 - np.exp(-ts / t1) / 6 - np.exp(-ts / t2) / 3
    assert fit["eps"] == pytest.approx(limit, rel=0.10)


@pytest.fixture(scope="module")
def wahwah_case(device, pulses):
    """Q_a Wah-Wah and Q_b DRAG superoperators (3 levels, quasi-static noise) and their induced phases."""
    system = open_system(device, OPEN_LEVELS, DT_NS, 2.0, 1e-3)
    sops = {key: gate_superops(system, *p) for key, p in pulses.items()}
    comp = {}
    for theta in ("pi", "pi/2"):
        ph = echo_phases(system, "qb", sops[("qb", "drag", "pi/2")], sops[("qb", "drag", "pi")],
                         sops[("qa", "wahwah", theta)], 4, 2.0, AXES["x"])
        comp[("qb", "qa", theta)] = phase_per_pulse(ph)[0]
    pairs = {"qa": PulsePair(sops[("qa", "wahwah", "pi")], sops[("qa", "wahwah", "pi/2")]),
             "qb": PulsePair(sops[("qb", "drag", "pi")], sops[("qb", "drag", "pi/2")])}
    return system, pairs, comp


def test_virtual_z_compensation_helps_qb_under_qa_wahwah(wahwah_case):
    system, pairs, comp = wahwah_case
    assert abs(np.rad2deg(comp[("qb", "qa", "pi")])) > 10  # the induced phase is large
    seqs = {k: draw_sequences(k, "experiment", 20, 2, 4, seed_for(3, k, "experiment")) for k in ("qa", "qb")}
    points = np.array([0, 5, 10, 15, 20])
    on = simulate_rb(system, seqs, pairs, 20.0, points, comp, order=("qa", "qb")).fidelity("qb").mean(axis=0)
    off = simulate_rb(system, seqs, pairs, 20.0, points, {}, order=("qa", "qb")).fidelity("qb").mean(axis=0)
    assert on[-1] > off[-1] + 0.05
    assert np.all(on[1:] >= off[1:] - 0.01)


def _direct_recoveries(s, seed: int, n_half: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The slow direct path: the ideal state vector gate by gate, one recovery draw at a time (the RNG
    stream continues after the trains' and Paulis' draws: ``n_half`` half-pulse draws, then the Paulis)."""
    from wahwah.experiments.rb_sequences import HALF_CHOICES, ideal_gate

    rng = np.random.default_rng(seed)
    rng.choice(4, size=(n_half, s.n_max + 1))
    probs = np.array([c[3] for c in PAULI_SETS[s.pauli_set]])
    rng.choice(len(probs), size=s.pauli_code.shape, p=probs)
    options = [(c, phase_of(c, a, g)) for c, a, g in HALF_CHOICES]
    code, phase, level = (np.zeros(s.pauli_code.shape, t) for t in (int, float, int))
    for q in range(s.n_sequences):
        psi = np.array([1.0, 0.0], dtype=complex)
        for k in range(s.n_max + 1):
            if k > 0 and abs(abs(psi[0]) ** 2 - 0.5) < 0.25:
                poles = [o for o in options if abs(abs((ideal_gate(*o, np.pi / 2) @ psi)[0]) ** 2 - 0.5) > 0.25]
                code[q, k], phase[q, k] = poles[rng.integers(len(poles))]
            end = ideal_gate(code[q, k], phase[q, k], np.pi / 2) @ psi if k > 0 else psi
            level[q, k] = int(abs((ideal_gate(s.pauli_code[q, k], s.pauli_phase[q, k], np.pi) @ end)[1]) ** 2 > 0.5)
            if k > 0:
                psi = ideal_gate(s.half_code[q, k], s.half_phase[q, k], np.pi / 2) @ psi
            psi = ideal_gate(s.pauli_code[q, k], s.pauli_phase[q, k], np.pi) @ psi
    return code, phase, level


@pytest.mark.parametrize("pauli_set", list(PAULI_SETS))
def test_pole_tracked_recoveries_equal_the_direct_state_vector_path(pauli_set):
    """draw_sequences tracks the ideal state as a pole for all sequences at once; its recoveries, their
    random choices (same RNG stream) and the ideal levels equal a gate-by-gate state-vector tracking."""
    s = draw_sequences("qb", pauli_set, 30, 3, 4, 77)
    code, phase, level = _direct_recoveries(s, 77, 3)
    np.testing.assert_array_equal(s.recovery_code, code)
    np.testing.assert_array_equal(s.recovery_phase, phase)
    np.testing.assert_array_equal(s.ideal_level, level)
    assert (code == PULSE).any() and (code == IDENTITY)[:, 1:].any()  # both kinds of recovery occur
