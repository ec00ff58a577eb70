"""Process tomography (issue 9): inversion of known channels, the CPTP fit, and the simulated chain."""

import numpy as np
import pytest

from wahwah.analysis.qpt import (design_matrix, exact_transfer_matrix, f_gate, invert_cptp, invert_lsq, leaked)
from wahwah.experiments.qpt import PREPARATIONS, PRE_ROTATIONS, ideal_unitary, qpt_bases, simulate_qpt
from wahwah.experiments.readout import TransmonPulses
from wahwah.experiments.rb_sequences import PULSE, ideal_gate
from wahwah.physics.decoherence import Noise
from wahwah.physics.engine import ideal_gate_superops, open_system

from conftest import DT_NS, OPEN_LEVELS

BETA = np.array([[0.9, 0.2, -0.4], [0.1, 0.8, 0.5]])
U = [ideal_unitary(s) for s in PREPARATIONS.values()]
V = [ideal_unitary(s) for s in PRE_ROTATIONS.values()]
DESIGN = design_matrix(BETA, U, V)


def kraus_outputs(kraus):
    """E(P2_q) (4, 3, 3) of a qubit -> qutrit channel given by Kraus operators (3 x 2)."""
    p2, _ = qpt_bases(3)
    return np.array([sum(k @ q[:2, :2] @ k.conj().T for k in kraus) for q in p2])


def voltages(kraus):
    """Noise-free voltages (15, 6, 2) of the ideal protocol on a channel, computed from its states directly."""
    out = np.zeros((len(V), len(U), 2))
    for n, u in enumerate(U):
        rho_in = (u[:, :1] @ u[:, :1].conj().T)[:2, :2]
        rho = sum(k @ rho_in @ k.conj().T for k in kraus)
        for m, v in enumerate(V):
            pops = np.real(np.diag(v @ rho @ v.conj().T))
            out[m, n] = BETA @ pops
    return out


def average_fidelity(kraus):
    """(1/6) sum over the six cardinal qubit states of <psi| E(psi) |psi>, directly."""
    states = [np.array(s, complex) / np.linalg.norm(s) for s in
              ([1, 0], [0, 1], [1, 1], [1, -1], [1, 1j], [1, -1j])]
    total = 0.0
    for s in states:
        rho = sum(k @ np.outer(s, s.conj()) @ k.conj().T for k in kraus)
        total += np.real(s.conj() @ rho[:2, :2] @ s)
    return total / 6


def channels():
    g, leak, phi = 0.3, 0.15, 0.7
    e = np.eye(3)[:, :2]
    return {"identity": [e],
            "amplitude damping": [np.array([[1, 0], [0, np.sqrt(1 - g)], [0, 0]]), np.array([[0, np.sqrt(g)], [0, 0], [0, 0]])],
            "leakage to |2>": [np.array([[1, 0], [0, np.sqrt(1 - leak)], [0, 0]]), np.array([[0, 0], [0, 0], [0, np.sqrt(leak)]])],
            "z rotation": [np.diag([1, np.exp(1j * phi), 0])[:, :2]]}


def test_design_has_full_rank():
    assert DESIGN.shape == (180, 36)
    assert np.linalg.matrix_rank(DESIGN) == 36


@pytest.mark.parametrize("name", list(channels()))
def test_least_squares_returns_known_channels(name):
    kraus = channels()[name]
    truth = exact_transfer_matrix(kraus_outputs(kraus))
    r = invert_lsq(voltages(kraus), DESIGN)
    np.testing.assert_allclose(r, truth, atol=1e-9)
    assert f_gate(r) == pytest.approx(average_fidelity(kraus), abs=1e-9)
    if name == "leakage to |2>":
        assert leaked(r) == pytest.approx(0.15 / 2, abs=1e-9)


@pytest.mark.parametrize("name", list(channels()))
def test_cptp_fit_is_a_channel_and_agrees_when_lsq_is_one(name):
    kraus = channels()[name]
    v = voltages(kraus)
    r, choi = invert_cptp(v, DESIGN)
    assert np.linalg.eigvalsh(choi).min() > -1e-8
    trace_out = sum(choi[np.ix_([a * 3 + k for a in range(2)], [b * 3 + k for b in range(2)])] for k in range(3))
    np.testing.assert_allclose(trace_out, np.eye(2), atol=1e-8)
    np.testing.assert_allclose(r, invert_lsq(v, DESIGN), atol=1e-5)  # interior point: ~sqrt(tol) on the cone boundary


def test_cptp_fit_repairs_a_noisy_inversion():
    kraus = channels()["amplitude damping"]
    v = voltages(kraus) + np.random.default_rng(3).normal(0, 0.03, (15, 6, 2))
    r, choi = invert_cptp(v, DESIGN)
    assert np.linalg.eigvalsh(choi).min() > -1e-8
    truth = exact_transfer_matrix(kraus_outputs(kraus))
    assert np.abs(r - truth).max() < 0.1


def ideal_qb_gates(system):
    """Ideal 01 and 12 pi and pi/2 rotations of Q_b (t_g = 16 ns of free decay around them), by (kind, theta)."""
    gates = {}
    for kind, carrier in (("01", "qb"), ("12", "qb12")):
        for theta, angle in (("pi", np.pi), ("pi/2", np.pi / 2)):
            u = np.eye(3, dtype=complex)
            block = slice(0, 2) if kind == "01" else slice(1, 3)
            u[block, block] = ideal_gate(PULSE, 0.0, angle)
            gates[(kind, theta)] = ideal_gate_superops(system, carrier, u, 16.0)
    return gates


@pytest.fixture(scope="module")
def ideal_chain(device):
    """Noise-free Q_b with ideal 01 and 12 pulses: the simulated protocol must invert to the engine's channel."""
    zero = {k: Noise(np.inf, np.inf, 0.0, 0.0) for k in ("qa", "qb")}
    system = open_system(device, OPEN_LEVELS, DT_NS, 4.0, 1e-4, noise=zero)
    gates = ideal_qb_gates(system)
    return system, TransmonPulses("qb", gates, {k: 0.0 for k in gates})


def test_simulated_protocol_inverts_to_the_exact_process(ideal_chain):
    system, pulses = ideal_chain
    out = simulate_qpt(system, pulses, np.array([0.0, 37.0, 250.0]))
    beta = BETA
    for t in range(3):
        pops = out["populations"][0, t]  # (15, 6, 3)
        v = pops @ beta.T
        r = invert_lsq(v, design_matrix(beta, U, V))
        exact = exact_transfer_matrix(out["channel_out"][0, t])
        np.testing.assert_allclose(r, exact, atol=1e-9)
        np.testing.assert_allclose(exact[:2, :2], np.eye(2), atol=1e-9)  # no decay: the identity


def test_compensated_induced_phase_leaves_the_identity(ideal_chain):
    """Q_a 'pulses' that are exact z rotations of Q_b, compensated: tomography and the exact process agree
    and both see the identity; without compensation the coherence rotates away."""
    from wahwah.experiments.qpt import QaTrain
    from wahwah.experiments.rb_sequences import draw_sequences
    from wahwah.physics.engine import GateSuperops
    from wahwah.physics.superop import frame_phases

    system, pulses = ideal_chain
    alpha = 0.4
    m = len(system.weights["qb"])
    z = np.broadcast_to(np.diag(frame_phases(3, alpha)), (m, 9, 9))
    fake = GateSuperops("qa", 16.0, {"qb": z}, {"qb": 0.0}, {}, {})
    seqs = draw_sequences("qa", "experiment", 10, 1, 3, 4)
    for comp, identity in ((alpha, True), (0.0, False)):
        train = QaTrain(seqs, fake, fake, {"pi": 0.0, "pi/2": 0.0}, {"pi": comp, "pi/2": comp}, 2.0)
        out = simulate_qpt(system, pulses, np.array([90.0]), train)
        exact = np.mean([exact_transfer_matrix(c) for c in out["channel_out"][:, 0]], axis=0)
        r = invert_lsq(out["populations"][:, 0].mean(axis=0) @ BETA.T, DESIGN)
        np.testing.assert_allclose(r, exact, atol=1e-9)
        assert (abs(f_gate(r) - 1) < 1e-9) == identity


def test_pre_rotation_populations_match_the_propagated_rotations(device):
    """The fast path (shared 01 pi head, last pulse into populations, jumps folded into the weights) gives
    the populations of propagating every pre-rotation in full, on a noisy Q_b with a telegraph ensemble."""
    from wahwah.experiments.qpt import _Trunk, pre_rotated_populations
    from wahwah.physics.engine import Batch

    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3, correlation_time_us={"qb": 2.0},
                         telegraph_states=4)
    assert system.jumps["qb"] is not None
    gates = ideal_qb_gates(system)
    pulses = TransmonPulses("qb", gates, {("01", "pi"): 0.3, ("01", "pi/2"): -0.2, ("12", "pi"): 0.1,
                                          ("12", "pi/2"): 0.05})
    ground = np.zeros(system.levels)
    ground[0] = 1.0
    batch = Batch(system, "qb", ground, 3)
    batch.pulse(gates[("01", "pi/2")], np.array([0.0, 0.7, 2.0]))
    batch.idle(53.0)
    trunk = _Trunk(batch, np.arange(3), np.array([0.1, -0.4, 1.3]))
    fast = pre_rotated_populations(trunk, pulses)
    for steps, got in zip(PRE_ROTATIONS.values(), fast):
        b, _ = trunk.rotate(pulses, steps)
        np.testing.assert_allclose(got, b.populations(), atol=1e-13)
    assert np.ptp([f[:, 1].mean() for f in fast]) > 0.1  # the rotations do differ
