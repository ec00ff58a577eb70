"""Fast Magnus propagators against QuTiP's direct integration; limits and frame rotations."""

import numpy as np
import pytest
import qutip

from wahwah.physics.model import driven_transmon, two_transmon_operators
from wahwah.physics.propagate import (chain, idle, pulse_propagator, reference_propagator, step_propagators,
                              with_phase)
from wahwah.physics.pulses import Shape

from conftest import DT_NS

SHAPES = [Shape(16.0, beta_ns=0.6), Shape(16.0, 0.9, 25.0, 1.85), Shape(16.0, 0.9, 12.5, 0.9)]
AMPLITUDES = [0.33, 0.72, 2.44]  # rad/ns: pi/2 and pi pulses of these shapes, roughly


def spectral(a):
    return np.linalg.norm(a, 2)


def reference(op, shape, amplitude, phase=0.0):
    return reference_propagator(qutip.Qobj(op.h0), qutip.Qobj(op.hx), qutip.Qobj(op.hy),
                                shape, amplitude, phase)


@pytest.mark.parametrize("k", range(3))
@pytest.mark.parametrize("transmon", ["qa", "qb"])
def test_magnus_matches_qutip_to_1e6(device, transmon, k):
    op = driven_transmon(device, transmon, "qa", 3)
    fast = pulse_propagator(op, SHAPES[k], AMPLITUDES[k], DT_NS)
    assert spectral(fast - reference(op, SHAPES[k], AMPLITUDES[k])) < 1e-6


def test_default_step_converged_against_ten_times_finer(device):
    op = driven_transmon(device, "qb", "qa", 3)
    coarse = pulse_propagator(op, SHAPES[2], AMPLITUDES[2], DT_NS)
    fine = pulse_propagator(op, SHAPES[2], AMPLITUDES[2], DT_NS / 10)
    assert spectral(coarse - fine) < 1e-6


def test_fourth_order_convergence(device):
    op = driven_transmon(device, "qa", "qa", 3)
    exact = pulse_propagator(op, SHAPES[1], AMPLITUDES[1], 0.01)
    errors = [spectral(pulse_propagator(op, SHAPES[1], AMPLITUDES[1], dt) - exact) for dt in (0.8, 0.4)]
    assert errors[0] / errors[1] > 12  # 2^4 = 16 for a fourth-order scheme


def test_unitary(device):
    u = pulse_propagator(driven_transmon(device, "qa", "qa", 4), SHAPES[1], AMPLITUDES[1], DT_NS)
    assert spectral(u.conj().T @ u - np.eye(4)) < 1e-12


def test_no_drive_limit_is_free_evolution(device):
    op = driven_transmon(device, "qb", "qa", 3)
    u = pulse_propagator(op, SHAPES[0], 0.0, DT_NS)
    assert spectral(u - idle(op, 16.0)) < 1e-12


def test_two_level_resonant_limit_rotates_by_the_area(device):
    """d = 2, on resonance, beta = 0: the rotation angle is lambda_1 times the pulse area."""
    op = driven_transmon(device, "qa", "qa", 2)
    shape = Shape(16.0, 0.5, 30.0)
    amplitude = 0.4
    u = pulse_propagator(op, shape, amplitude, DT_NS)
    theta = amplitude * shape.area()
    expected = np.array([[np.cos(theta / 2), -1j * np.sin(theta / 2)],
                         [-1j * np.sin(theta / 2), np.cos(theta / 2)]])
    assert spectral(u - expected) < 1e-8


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_phase_is_a_frame_rotation(device, seed):
    """A pulse of drive phase phi equals the phase-0 pulse conjugated by exp(i phi n)."""
    phi = np.random.default_rng(seed).uniform(0, 2 * np.pi)
    op = driven_transmon(device, "qb", "qa", 3)
    u0 = pulse_propagator(op, SHAPES[1], AMPLITUDES[1], DT_NS)
    direct = reference(op, SHAPES[1], AMPLITUDES[1], phi)
    assert spectral(with_phase(u0, phi) - direct) < 1e-6
    stack = with_phase(u0, np.array([phi, phi + 1.0]))
    assert stack.shape == (2, 3, 3) and spectral(stack[0] - with_phase(u0, phi)) < 1e-14


def test_factorised_pair_equals_full_two_transmon_integration(device):
    """The sum Hamiltonian propagates as U_a x U_b: check against QuTiP on the 9-dim space."""
    shape, amplitude = SHAPES[2], AMPLITUDES[2]
    ua = pulse_propagator(driven_transmon(device, "qa", "qa", 3), shape, amplitude, DT_NS)
    ub = pulse_propagator(driven_transmon(device, "qb", "qa", 3), shape, amplitude, DT_NS)
    full = reference_propagator(*two_transmon_operators(device, "qa", 3), shape, amplitude)
    assert spectral(np.kron(ua, ub) - full) < 2e-6


def test_chain_is_the_ordered_product(device):
    steps = step_propagators(driven_transmon(device, "qa", "qa", 3), SHAPES[0], 0.5, 1.0)
    acc = np.eye(3)
    for s in steps:
        acc = s @ acc
    assert spectral(chain(steps) - acc) < 1e-13
