"""Exact RB quantities of a gate set (issue 19, §1): leakage and seepage, decay eigenvalues, expected decay."""

import numpy as np
import pytest

from wahwah.analysis import leakage_rates as lr
from wahwah.analysis.rb import bootstrap, fit_decay
from wahwah.experiments.rb import PulsePair, ideal_pairs, simulate_rb
from wahwah.experiments.rb_sequences import draw_sequences, ideal_gate, seed_for
from wahwah.physics.decoherence import Noise
from wahwah.physics.engine import gate_superops, open_system

from conftest import DT_NS, OPEN_LEVELS


def _kraus_channel(kraus: list[np.ndarray]) -> np.ndarray:
    """Column-stacked superoperator of a Kraus channel."""
    return sum(np.kron(k.conj(), k) for k in kraus)


def leaky_channel(q: float, s: float, p: float) -> np.ndarray:
    """Three levels: |0>, |1> leak to |2> with probability q, |2> returns with s to the mixed qubit state,
    then depolarisation of the qubit with parameter p. L1 = q, L2 = s, lambda_dep = p (1 - q)."""
    e = np.eye(3)
    ket = lambda i, j: np.outer(e[i], e[j])  # noqa: E731
    leak = [np.sqrt(q) * ket(2, j) for j in range(2)] + [np.sqrt(s / 2) * ket(j, 2) for j in range(2)]
    keep = np.diag([np.sqrt(1 - q), np.sqrt(1 - q), np.sqrt(1 - s)])
    k = _kraus_channel(leak + [keep])
    paulis = [np.diag([1, 1, 0]).astype(complex)] + [np.pad(m, ((0, 1), (0, 1))) for m in (
        np.array([[0, 1], [1, 0]]), np.array([[0, -1j], [1j, 0]]), np.diag([1.0, -1.0]))]
    p_l = _kraus_channel([np.diag([0, 0, 1.0])])
    depol = p * np.eye(9) + (1 - p) * (_kraus_channel(paulis) / 4 + p_l)  # |2><2| and the rest untouched
    return depol @ k


def _embedded(u: np.ndarray) -> np.ndarray:
    v = np.eye(3, dtype=complex)
    v[:2, :2] = u
    return np.kron(v.conj(), v)


def synthetic_twirl(noise: np.ndarray, pauli_set: str = "experiment") -> np.ndarray:
    """The step twirl of ideal gates with ``noise`` after every pi/2 pulse (Paulis ideal): one noise per step."""
    slots = []
    for role in ("pi2", "pauli"):
        theta = np.pi if role == "pauli" else np.pi / 2
        choices = []
        for code, phase, prob in lr.role_choices(pauli_set, role):
            u = ideal_gate(code, phase, theta)
            channel = _embedded(u) if role == "pauli" else noise @ _embedded(u)
            choices.append(lr.Choice(prob, lr.pole_map(u), lr.ideal_superop(u), channel))
        slots.append(lr.Own(tuple(choices)))
    x = np.eye(36, dtype=complex).reshape(4, 9, 36)
    for s in slots:
        x = lr.apply_twirl(s, x)
    return x.reshape(36, 36)


@pytest.mark.parametrize("q, s, p", [(0.02, 0.1, 0.97), (0.2, 0.35, 0.9), (0.0, 0.0, 0.99)])
def test_synthetic_leaky_channel_is_recovered(q, s, p):
    noise = leaky_channel(q, s, p)
    assert lr.leakage_seepage(noise, 3) == pytest.approx((q, s), abs=1e-12)
    out = lr.step_quantities(synthetic_twirl(noise), 3)
    assert out["L1"] == pytest.approx(q, abs=1e-12)
    assert out["L2"] == pytest.approx(s, abs=1e-12)
    assert out["lambda_dep"] == pytest.approx(p * (1 - q), abs=1e-10)
    assert out["eps_exact"] == pytest.approx((1 - p * (1 - q)) / 2, abs=1e-10)
    assert out["lambda_leak"] == pytest.approx(1 - q - s, abs=1e-10)
    # W&G eq. 15 against a direct average over qubit states (the 6 poles are a 2-design)
    fid = [np.real(np.conj(v) @ (noise @ v)) for v in
           (np.kron(k.conj(), k) for k in (np.append(pole, 0) for pole in lr.POLES))]
    assert out["subspace_error"] == pytest.approx(1 - np.mean(fid), abs=1e-10)


@pytest.fixture(scope="module")
def dephasing_only(device):
    """Three levels, white dephasing only (no T1, no quasi-static part): nothing leaves or enters |2>."""
    noise = {k: Noise(np.inf, np.inf, 1 / 4000.0, 0.0) for k in ("qa", "qb")}
    return open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4, noise=noise)


def test_no_leakage_gives_zero_rates_and_the_standard_family_finds_the_exact_eps(dephasing_only):
    system, tg, tb, n_max = dephasing_only, 16.0, 2.0, 100
    pairs = ideal_pairs(system, tg)
    model = lr.CaseModel(lr.Channels(system, "qb", pairs, {}), ("qb",), "experiment", tg, tb)
    out, decay = lr.case_quantities(model, n_max)
    assert abs(out["L1"]) < 1e-12 and abs(out["L2"]) < 1e-12
    assert np.abs(decay["P2"]).max() < 1e-12
    assert out["A_predicted"] == pytest.approx(0.5, abs=1e-6)
    # 200 independent sequences (one randomisation per train: the bootstrap over sequences is then valid),
    # unweighted (weights from each point's own SEM pull the fit low by ~12 % here)
    seqs = draw_sequences("qb", "experiment", n_max, 200, 1, seed_for(19, "qb", "experiment"))
    points = np.unique(np.linspace(0, n_max, 25).round().astype(int))
    f = simulate_rb(system, {"qb": seqs}, pairs, tb, points).fidelity("qb")
    fit = bootstrap(points, f, "standard_spam", 200, seed=1, sigma_from_sem=False)
    assert fit["eps_ci_low"] <= out["eps_exact"] <= fit["eps_ci_high"]
    assert 1e-3 < out["eps_exact"] < 2e-2  # a real decay: the check has teeth
    # the paper's form forces F(0) = 1, but the data point N = 1 ends with an identity recovery (P_0 leaves
    # the state on a pole): F(1) = F(0), and the forced form reads the decay low even on the exact mean
    np.testing.assert_allclose(decay["fidelity"][1], decay["fidelity"][0], atol=2e-3)
    paper_form = fit_decay(np.arange(n_max + 1), decay["fidelity"], "standard")["eps"]
    assert paper_form < 0.95 * out["eps_exact"]


@pytest.fixture(scope="module")
def drag_pair(device, pulses):
    system = open_system(device, OPEN_LEVELS, DT_NS, 2.0, 1e-3)
    sops = {key: gate_superops(system, *p) for key, p in pulses.items() if key[1] == "drag"}
    pairs = {c: PulsePair(sops[(c, "drag", "pi")], sops[(c, "drag", "pi/2")]) for c in ("qa", "qb")}
    comp = {("qa", "qa", "pi"): 0.01, ("qb", "qa", "pi"): 0.3, ("qb", "qa", "pi/2"): 0.15, ("qa", "qb", "pi"): -0.05}
    return system, pairs, comp


@pytest.mark.parametrize("pauli_set", ["experiment", "corrected"])
def test_averaged_channel_predicts_the_mean_of_simulated_decays(drag_pair, pauli_set):
    """Alternating RB of Q_a DRAG and Q_b DRAG (Q_b leaks strongly under Q_a's pulses): the exact expected
    decay agrees with 400 simulated sequences within their sampling error (over trains), for both targets."""
    system, pairs, comp = drag_pair
    tg, tb, n_max, trains = 16.0, 20.0, 16, 20
    seqs = {k: draw_sequences(k, pauli_set, n_max, trains, 20, seed_for(5, k, pauli_set)) for k in ("qa", "qb")}
    r = simulate_rb(system, seqs, pairs, tb, np.arange(n_max + 1), comp, order=("qa", "qb"))
    for target in ("qa", "qb"):
        model = lr.CaseModel(lr.Channels(system, target, pairs, comp), ("qa", "qb"), pauli_set, tg, (tb - tg) / 2)
        out, decay = lr.case_quantities(model, n_max)
        f = r.fidelity(target)
        per_train = f.reshape(trains, -1, n_max + 1).mean(axis=1)
        sem = per_train.std(axis=0, ddof=1) / np.sqrt(trains)
        assert np.all(np.abs(f.mean(axis=0) - decay["fidelity"]) < 4 * sem + 1e-6), target
        leaked = r.leaked(target).reshape(trains, -1, n_max + 1).mean(axis=1)
        assert np.all(np.abs(leaked.mean(axis=0) - decay["P2"]) < 4 * leaked.std(axis=0, ddof=1) / np.sqrt(trains)
                      + 1e-6)
        assert out["twirl_residual"] < 1e-4
    # Q_b: the leakage the estimator must see; its asymptote is the leaky one
    assert out["L1"] > 0.05 and out["A_predicted"] < 0.4
    assert decay["fidelity"][-1] == pytest.approx(out["A_predicted"], abs=0.02)


def test_poles_and_recoveries():
    for code, phase, prob in lr.role_choices("corrected", "recovery"):
        perm = lr.pole_map(ideal_gate(code, phase, np.pi / 2))
        assert np.all(~lr.EQUATOR[perm[prob > 0]])  # every recovery used ends on a pole
    total = sum(prob for *_, prob in lr.role_choices("experiment", "recovery"))
    np.testing.assert_allclose(total, 1.0)
    with pytest.raises(ValueError, match="poles"):
        lr.pole_map(ideal_gate(1, 0.0, np.pi / 4))


@pytest.mark.parametrize("pauli_set", ["experiment", "corrected"])
def test_own_pulses_at_every_phase_equal_their_direct_propagation(drag_pair, pauli_set):
    """The fast path: an own slot propagates each pulse once (phase 0) and reaches every drive phase by
    frames, Ad(D(phi)) S(0) Ad(D(-phi)); that must equal the pulse propagated at phi (noise members,
    their jumps and the spectator compensation included), and the stationary pole distribution must be
    invariant under one step."""
    system, pairs, comp = drag_pair
    for target in ("qa", "qb"):
        ch = lr.Channels(system, target, pairs, comp)
        direct = lr.Channels(system, target, pairs, comp)
        for role in ("pauli", "pi2", "recovery"):
            slot = ch.own_slot(pauli_set, role, 16.0)
            for c, (code, phase, _) in zip(slot.choices, lr.role_choices(pauli_set, role)):
                if code == lr.PULSE:
                    theta = lr.THETA_OF_ROLE[role]
                    np.testing.assert_allclose(c.dense, direct.pulse(target, theta, phase), atol=1e-12)
                    assert phase == 0.0 or c.channel is ch.pulse(target, theta, 0.0)  # shared, not recomputed
    pi = lr.stationary_poles(pauli_set)
    step = lr.pole_transition(pauli_set, "pauli") @ lr.pole_transition(pauli_set, "pi2")
    np.testing.assert_allclose(step @ pi, pi, atol=1e-12)
    assert pi.sum() == pytest.approx(1.0)
