"""Gate calibration: angle realised, least error, virtual-Z convention, invalid shapes."""

import numpy as np
import pytest

from wahwah.control.gates import CalibrationError, calibrate, gate_error, internal_leakage, rotation_angle, rx
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import Shape

from conftest import DT_NS


def rz(a):
    return np.diag([np.exp(-0.5j * a), np.exp(0.5j * a)])


def test_gate_error_conventions():
    theta = np.pi / 2
    assert gate_error(rx(theta), theta) == pytest.approx(0.0, abs=1e-14)
    assert gate_error(rz(0.3) @ rx(theta), theta) == pytest.approx(0.0, abs=1e-14)  # virtual Z after
    assert gate_error(rx(theta) @ rz(0.3), theta) > 1e-3  # a Z before is an axis error
    assert gate_error(rx(theta + 0.01), theta) == pytest.approx((2 / 3) * np.sin(0.005) ** 2, rel=1e-6)
    leaky = np.diag([1.0, np.sqrt(0.99), 0.0]).astype(complex)
    assert internal_leakage(leaky) == pytest.approx(0.005)


@pytest.mark.parametrize("shape, theta", [(Shape(16.0, beta_ns=0.6), np.pi),
                                          (Shape(16.0, beta_ns=0.6), np.pi / 2),
                                          (Shape(16.0, 0.9, 25.0, 1.85), np.pi / 2),
                                          (Shape(20.0, 0.23, 13.8, 0.62), np.pi)])
def test_calibrated_gate_realises_theta_with_small_error(pair, shape, theta):
    gate = calibrate(pair["qa"], shape, theta, 1.0, DT_NS)
    u = pulse_propagator(pair["qa"], gate.shape, gate.amplitude, DT_NS)
    assert rotation_angle(u) == pytest.approx(theta, abs=0.05)
    assert gate.gate_error < 3e-3
    assert gate.gate_error >= gate.internal_leakage * 0.99  # leakage is part of the error
    assert abs(gate.amplitude / gate.first_estimate - 1) < 0.02  # area rule is a good start


def test_calibration_is_a_minimum(pair):
    base = calibrate(pair["qa"], Shape(16.0, beta_ns=0.6), np.pi, 1.0, DT_NS)
    for d_beta in (-0.1, 0.1):
        moved = calibrate(pair["qa"], base.shape.with_beta(base.shape.beta_ns + d_beta), np.pi, 1.0,
                          DT_NS, fix_beta=True)
        assert moved.gate_error > base.gate_error
    for factor in (0.995, 1.005):
        u = pulse_propagator(pair["qa"], base.shape, base.amplitude * factor, DT_NS)
        assert gate_error(u, np.pi) > base.gate_error


def test_drag_beta_reduces_error_versus_gaussian(pair):
    gauss = calibrate(pair["qa"], Shape(16.0), np.pi / 2, 1.0, DT_NS, fix_beta=True)
    drag = calibrate(pair["qa"], Shape(16.0), np.pi / 2, 1.0, DT_NS)
    assert drag.shape.beta_ns > 0  # positive beta, as in Table S3, for negative anharmonicity
    assert drag.gate_error < 0.5 * gauss.gate_error
    # a plain Gaussian pi pulse cannot invert Q_a at 16 ns: the Stark shift of |1> detunes it
    with pytest.raises(CalibrationError, match="rotates by"):
        calibrate(pair["qa"], Shape(16.0), np.pi, 1.0, DT_NS, fix_beta=True)


def test_no_area_is_invalid(pair):
    with pytest.raises(CalibrationError):
        calibrate(pair["qa"], Shape(16.0, Am=1.0, fm_MHz=0.0), np.pi, 1.0, DT_NS)
