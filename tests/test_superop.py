"""Superoperators: convergence, frames, factorisation, physical limits (issue 4, sections 1, 3, 4)."""

import numpy as np
import pytest
import qutip

from wahwah.physics.decoherence import Noise, collapse_operators
from wahwah.physics.device import TWO_PI
from wahwah.physics.model import DrivenTransmon, driven_transmon, two_transmon_operators
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.superop import (frame_phases, idle_superop, open_transmon, pulse_superop, reference_superop,
                            shape_drive, to_own_frame, unvec, vec, with_phase)

from conftest import DT_NS as DT, OPEN_LEVELS as LEVELS

TOL = 1e-6  # spectral-norm accuracy target of a gate superoperator


def spectral(a):
    return np.linalg.norm(a, 2)


# Worst cases: largest Omega_Q (Wah-Wah pi/2, beta 1.85) and both carriers on both transmons.
CASES = [(("qa", "wahwah", "pi/2"), "qa"), (("qa", "wahwah", "pi/2"), "qb"), (("qa", "wahwah", "pi"), "qb"),
         (("qb", "drag", "pi"), "qa"), (("qb", "drag", "pi"), "qb")]


@pytest.mark.parametrize("gate,transmon", CASES)
def test_superop_converged_against_tight_qutip(device, system, pulses, gate, transmon):
    shape, amp, carrier = pulses[gate]
    noise = system.noise[transmon]
    dw = float(system.detunings[transmon][0])  # the most detuned member
    op = driven_transmon(device, transmon, carrier, LEVELS)
    ref = reference_superop(op, noise, dw, shape_drive(shape, amp), shape.tg_ns)
    ot = open_transmon(op, noise, np.array([dw]))
    err = spectral(pulse_superop(ot, shape, amp, DT)[0] - ref)
    coarse = spectral(pulse_superop(ot, shape, amp, 2 * DT)[0] - ref)
    assert err <= TOL
    assert coarse > 4 * err  # fourth order: the error is the scheme's, not the reference's


def test_default_qutip_tolerances_are_not_enough(device, system, pulses):
    """Why the tolerances are set: QuTiP's defaults miss the 1e-6 target on a 16 ns gate."""
    shape, amp, carrier = pulses[("qa", "wahwah", "pi/2")]
    op = driven_transmon(device, "qa", carrier, LEVELS)
    noise = system.noise["qa"]
    tight = reference_superop(op, noise, 0.0, shape_drive(shape, amp), shape.tg_ns)
    ham = qutip.QobjEvo([qutip.Qobj(op.h0), [qutip.Qobj(op.hx), lambda t: float(shape_drive(shape, amp)(t)[0])],
                         [qutip.Qobj(op.hy), lambda t: float(shape_drive(shape, amp)(t)[1])]])
    default = qutip.propagator(ham, shape.tg_ns, c_ops=collapse_operators(noise, LEVELS)).full()
    assert spectral(default - tight) > TOL


def test_no_decoherence_limit_is_the_unitary_path(device, pulses):
    shape, amp, carrier = pulses[("qa", "wahwah", "pi")]
    quiet = Noise(1e30, 1e30, 0.0, 0.0)
    for transmon in ("qa", "qb"):
        op = driven_transmon(device, transmon, carrier, LEVELS)
        s = pulse_superop(open_transmon(op, quiet, np.zeros(1)), shape, amp, DT)[0]
        u = pulse_propagator(op, shape, amp, DT)
        assert np.allclose(s, np.kron(u.conj(), u), atol=1e-12)  # column stacking: U* (x) U


def choi(s):
    d = int(round(np.sqrt(s.shape[0])))
    c = np.zeros((d * d, d * d), dtype=complex)
    for i in range(d):
        for j in range(d):
            e = np.zeros((d, d))
            e[i, j] = 1.0
            c += np.kron(e, unvec(s @ vec(e)))
    return c


@pytest.mark.parametrize("transmon", ["qa", "qb"])
def test_trace_preserving_and_completely_positive(system, pulses, transmon):
    shape, amp, carrier = pulses[("qa", "wahwah", "pi")]
    stack = pulse_superop(system.open_transmon(transmon, carrier), shape, amp, DT)
    eye = vec(np.eye(LEVELS))
    for s in list(stack) + list(system.idle(transmon, 700.0)):
        assert np.allclose(eye.conj() @ s, eye.conj(), atol=1e-10)  # Tr E(rho) = Tr rho
        assert np.linalg.eigvalsh(choi(s)).min() > -1e-9


def test_t1_limit_population_decay(device):
    noise = Noise(5650.0, 3660.0, 0.0, 0.0)
    ot = open_transmon(driven_transmon(device, "qb", "qb", LEVELS), noise, np.zeros(1))
    rho1 = np.diag([0.0, 1.0, 0.0]).astype(complex)
    rho2 = np.diag([0.0, 0.0, 1.0]).astype(complex)
    for t in (100.0, 2000.0, 9000.0):
        s = idle_superop(ot.l0, t)[0]
        assert np.real(unvec(s @ vec(rho1))[1, 1]) == pytest.approx(np.exp(-t / 5650.0), rel=1e-10)
        assert np.real(unvec(s @ vec(rho2))[2, 2]) == pytest.approx(np.exp(-t / 3660.0), rel=1e-10)


def test_level_two_dephases_twice_as_fast_in_frequency(device):
    """White dephasing sqrt(2 gamma) n: rho_01, rho_12 decay at gamma, rho_02 at 4 gamma."""
    gamma = 1e-3
    ot = open_transmon(driven_transmon(device, "qb", "qb", LEVELS), Noise(1e30, 1e30, gamma, 0.0), np.zeros(1))
    rho = np.full((3, 3), 1 / 3, dtype=complex)
    out = unvec(idle_superop(ot.l0, 300.0)[0] @ vec(rho))
    assert abs(out[0, 1]) == pytest.approx(np.exp(-gamma * 300) / 3, rel=1e-9)
    assert abs(out[1, 2]) == pytest.approx(np.exp(-gamma * 300) / 3, rel=1e-9)
    assert abs(out[0, 2]) == pytest.approx(np.exp(-4 * gamma * 300) / 3, rel=1e-9)


def test_phase_and_start_time_conjugation_against_direct_integration(device, system, pulses, rng):
    """A pulse of the other carrier, random phase and start time, in the spectator's qubit frame."""
    for gate, spectator in ((("qa", "wahwah", "pi/2"), "qb"), (("qb", "drag", "pi"), "qa")):
        shape, amp, carrier = pulses[gate]
        offset = TWO_PI * (device.transmons[spectator].f01_GHz - device.carrier_GHz(carrier))
        noise, dw = system.noise[spectator], float(system.detunings[spectator][-1])
        s_c = pulse_superop(open_transmon(driven_transmon(device, spectator, carrier, LEVELS), noise,
                                          np.array([dw])), shape, amp, DT)
        cached = to_own_frame(s_c, offset, shape.tg_ns)[0]
        carrier_op = driven_transmon(device, spectator, carrier, LEVELS)  # couplings of this carrier
        own = DrivenTransmon(driven_transmon(device, spectator, spectator, LEVELS).h0, carrier_op.hx, carrier_op.hy)
        for _ in range(2):
            phi, t0 = rng.uniform(0, 2 * np.pi), rng.uniform(0, 300.0)
            direct = reference_superop(own, noise, dw, shape_drive(shape, amp, phi, offset, t0), shape.tg_ns,
                                       t0_ns=t0)
            assert spectral(with_phase(cached, phi + offset * t0) - direct) <= 2 * TOL
    # and the drive phase of a pulse on its own transmon
    shape, amp, carrier = pulses[("qa", "wahwah", "pi")]
    own = driven_transmon(device, "qa", "qa", LEVELS)
    s = pulse_superop(open_transmon(own, system.noise["qa"], np.zeros(1)), shape, amp, DT)[0]
    phi = rng.uniform(0, 2 * np.pi)
    direct = reference_superop(own, system.noise["qa"], 0.0, shape_drive(shape, amp, phi), shape.tg_ns)
    assert spectral(with_phase(s, phi) - direct) <= TOL
    assert spectral(s - direct) > 1e-2  # the conjugation matters


def apply_product(sa, sb, rho, d):
    """(E_a (x) E_b)(rho) for column-stacked single-transmon superoperators."""
    a4, b4 = sa.reshape(d, d, d, d), sb.reshape(d, d, d, d)
    out = np.einsum("PQpq,RSrs,qspr->QSPR", a4, b4, rho.reshape(d, d, d, d))
    return out.reshape(d * d, d * d)


def test_factorised_channel_equals_full_two_transmon_mesolve(device, system, pulses, rng):
    shape, amp, carrier = pulses[("qa", "wahwah", "pi")]
    dws = {k: float(system.detunings[k][0]) for k in ("qa", "qb")}
    h0, hx, hy = two_transmon_operators(device, carrier, LEVELS)
    eye, n = qutip.qeye(LEVELS), qutip.num(LEVELS)
    h0 = h0 + dws["qa"] * qutip.tensor(n, eye) + dws["qb"] * qutip.tensor(eye, n)
    c_ops = ([qutip.tensor(c, eye) for c in collapse_operators(system.noise["qa"], LEVELS)]
             + [qutip.tensor(eye, c) for c in collapse_operators(system.noise["qb"], LEVELS)])
    drive = shape_drive(shape, amp)
    ham = qutip.QobjEvo([h0, [hx, lambda t: float(drive(t)[0])], [hy, lambda t: float(drive(t)[1])]])
    psi = rng.normal(size=LEVELS**2) + 1j * rng.normal(size=LEVELS**2)  # entangled in general
    psi /= np.linalg.norm(psi)
    rho0 = qutip.Qobj(np.outer(psi, psi.conj()), dims=[[LEVELS, LEVELS], [LEVELS, LEVELS]])
    full = qutip.mesolve(ham, rho0, [0.0, shape.tg_ns], c_ops,
                         options={"atol": 1e-12, "rtol": 1e-11, "max_step": shape.tg_ns / 400,
                                  "nsteps": 10**7}).states[-1].full()
    s = {k: pulse_superop(open_transmon(driven_transmon(device, k, carrier, LEVELS), system.noise[k],
                                        np.array([dws[k]])), shape, amp, DT)[0] for k in ("qa", "qb")}
    fact = apply_product(s["qa"], s["qb"], rho0.full(), LEVELS)
    assert np.abs(fact - full).max() < 1e-6


def test_frame_phases_match_conjugation(rng):
    rho = rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3))
    d = np.diag(np.exp(1j * 0.7 * np.arange(3)))
    assert np.allclose(frame_phases(3, 0.7) * vec(rho), vec(d @ rho @ d.conj().T))


def test_fast_idle_equals_expm(system):
    for k in ("qa", "qb"):
        for t in (0.0, 2.0, 123.0, 4000.0):
            fast = system.idle(k, t)
            exact = idle_superop(system.open_transmon(k, k).l0, t)
            assert np.abs(fast - exact).max() < 1e-10


def test_real_basis_superop_equals_the_complex_expm_path(device, system, pulses):
    """pulse_superop works in the Hermitian basis (real generators): the same superoperators as exponentiating
    the complex Liouvillians step by step, and the basis makes every Liouvillian real."""
    from scipy.linalg import expm

    from wahwah.physics.propagate import _A1, _A2, _NODES, chain, n_steps
    from wahwah.physics.superop import hermitian_basis

    shape, amp, carrier = pulses[("qa", "wahwah", "pi/2")]
    ot = system.open_transmon("qb", carrier)
    u = hermitian_basis(LEVELS)
    np.testing.assert_allclose(u.conj().T @ u, np.eye(LEVELS**2), atol=1e-14)
    for x in (ot.l0, ot.lx, ot.ly):
        assert np.abs(np.imag(u.conj().T @ x @ u)).max() < 1e-12
    assert np.abs(ot.l0.imag).max() > 1e-3  # complex in the vec basis
    n = n_steps(shape.tg_ns, DT)
    h = shape.tg_ns / n
    gens = [ot.l0[:, None] + np.einsum("n,ij->nij", amp * shape.unit_envelopes(np.arange(n) * h + c * h)[0], ot.lx)
            + np.einsum("n,ij->nij", amp * shape.unit_envelopes(np.arange(n) * h + c * h)[1], ot.ly) for c in _NODES]
    steps = expm(h * (_A1 * gens[0] + _A2 * gens[1])) @ expm(h * (_A2 * gens[0] + _A1 * gens[1]))
    np.testing.assert_allclose(pulse_superop(ot, shape, amp, DT), chain(np.moveaxis(steps, 1, 0)), atol=1e-12)


def test_numpy_liouvillian_is_qutips(device, system):
    """open_transmon builds its Liouvillians without QuTiP: the same matrices as qutip.liouvillian."""
    from wahwah.physics.superop import liouvillian

    op = driven_transmon(device, "qb", "qa", LEVELS)
    c_ops = collapse_operators(system.noise["qb"], LEVELS)
    assert len(c_ops) == 3
    h = qutip.Qobj(op.h0) + 0.01 * qutip.num(LEVELS)
    want = qutip.liouvillian(h, c_ops).full()
    np.testing.assert_allclose(liouvillian(h.full(), [c.full() for c in c_ops]), want, atol=1e-15)
    np.testing.assert_allclose(liouvillian(op.hx), qutip.liouvillian(qutip.Qobj(op.hx)).full(), atol=1e-15)
