"""Envelopes of Eqs. (1)-(2), the area-preserving amplitude estimate, phases and sampling."""

import numpy as np
import pytest
from scipy.integrate import quad

from wahwah.physics.pulses import Shape, area_amplitude, rotate, sampled_waveform


def test_gaussian_centred_truncated_sigma_tg_over_4():
    shape = Shape(16.0)
    assert shape.sigma == 4.0
    t = np.array([-0.1, 0.0, 4.0, 8.0, 16.0, 16.1])
    i, q = shape.unit_envelopes(t)
    assert i[3] == pytest.approx(1.0)
    assert i[2] == pytest.approx(np.exp(-0.5))
    assert i[1] == pytest.approx(np.exp(-2.0))  # literal Eq. (1): edge value not subtracted
    assert i[0] == 0.0 and i[-1] == 0.0
    assert np.all(q == 0.0)  # beta = 0


@pytest.mark.parametrize("shape", [Shape(16.0, beta_ns=0.6), Shape(16.0, 0.9, 25.0, 1.85),
                                   Shape(20.0, -0.65, 15.0, 0.6, edge_offset=True)])
def test_quadrature_is_beta_times_derivative(shape):
    t = np.linspace(0.5, shape.tg_ns - 0.5, 50)
    h = 1e-5
    numeric = (shape.unit_envelopes(t + h)[0] - shape.unit_envelopes(t - h)[0]) / (2 * h)
    assert shape.unit_envelopes(t)[1] == pytest.approx(shape.beta_ns * numeric, abs=1e-8)


def test_wahwah_modulation_at_centre():
    shape = Shape(16.0, Am=0.9, fm_MHz=25.0)
    assert shape.unit_envelopes(np.array([8.0]))[0][0] == pytest.approx(0.1)


def test_edge_offset_vanishes_at_edges():
    i, _ = Shape(16.0, edge_offset=True).unit_envelopes(np.array([0.0, 16.0]))
    assert i == pytest.approx([0.0, 0.0], abs=1e-15)


@pytest.mark.parametrize("am, fm", [(0.9, 12.5), (0.9, 25.0), (-0.8, 17.5), (0.3585, 99.6)])
def test_area_estimate_equals_supplement_rule(am, fm):
    sigma = 4.0
    i_drag = quad(lambda t: np.exp(-t**2 / (2 * sigma**2)), 0, 2 * sigma)[0]
    i_ww = quad(lambda t: np.exp(-t**2 / (2 * sigma**2)) * np.cos(2 * np.pi * fm * 1e-3 * t), 0, 2 * sigma)[0]
    a_drag = area_amplitude(Shape(16.0), np.pi, 1.0)
    expected = a_drag * i_drag / (i_drag - am * i_ww)
    assert area_amplitude(Shape(16.0, am, fm), np.pi, 1.0) == pytest.approx(expected, rel=1e-9)


def test_area_estimate_rejects_zero_area():
    with pytest.raises(ValueError, match="no positive area"):
        area_amplitude(Shape(16.0, Am=1.0, fm_MHz=0.0), np.pi, 1.0)


def test_phase_rotates_quadratures():
    i, q = np.array([1.0, 0.3]), np.array([0.0, -0.2])
    i2, q2 = rotate(i, q, np.pi / 2)
    assert i2 == pytest.approx(-q) and q2 == pytest.approx(i)
    i3, q3 = rotate(i, q, 1.234)
    assert np.hypot(i3, q3) == pytest.approx(np.hypot(i, q))


def test_sampled_waveform_on_clock():
    shape = Shape(16.0, 0.9, 25.0, 1.85)
    wave = sampled_waveform(shape, 0.5, rate_GSps=1.2)
    assert len(wave) == round(16 * 1.2)
    assert np.diff(wave.t_ns) == pytest.approx(np.full(len(wave) - 1, 1 / 1.2))
    i, q = shape.unit_envelopes(wave.t_ns.to_numpy())
    assert wave.I_MHz.to_numpy() == pytest.approx(0.5 * i * 1e3 / (2 * np.pi))
    assert wave.Q_MHz.to_numpy() == pytest.approx(0.5 * q * 1e3 / (2 * np.pi))
