"""Device model: every transition sits where the paper's frequency table puts it."""

import numpy as np
import pytest

from wahwah.physics.device import load_device
from wahwah.physics.model import driven_transmon

from conftest import DEVICE_FILE

TWO_PI = 2 * np.pi


@pytest.mark.parametrize("bias, delta_MHz", [(1, 57.0), (2, -60.0), (3, -81.0)])
def test_delta_per_bias_point(bias, delta_MHz):
    assert load_device(DEVICE_FILE, bias).delta_MHz() == pytest.approx(delta_MHz, abs=1e-9)


@pytest.mark.parametrize("bias", [1, 2, 3])
def test_transitions_in_frame_of_qa_drive(bias):
    dev = load_device(DEVICE_FILE, bias)
    qa = driven_transmon(dev, "qa", "qa", 3).energies / TWO_PI * 1e3  # MHz
    qb = driven_transmon(dev, "qb", "qa", 3).energies / TWO_PI * 1e3
    fa, fb = dev.transmons["qa"], dev.transmons["qb"]
    assert qa[1] - qa[0] == pytest.approx(0.0, abs=1e-9)  # Q_a 0-1 resonant with its drive
    assert qa[2] - qa[1] == pytest.approx(-367.0, abs=1e-9)  # Q_a 1-2 at Delta_a
    assert qb[1] - qb[0] == pytest.approx((fb.f01_GHz - fa.f01_GHz) * 1e3, abs=1e-9)
    assert qb[2] - qb[1] == pytest.approx(dev.delta_MHz(), abs=1e-9)  # Q_b 1-2 at delta
    # the paper's printed "delta Pi_2^b" would put |2_b> at delta; the table needs 2 delta - Delta_b
    assert qb[2] == pytest.approx(2 * dev.delta_MHz() - fb.anharmonicity_MHz, abs=1e-9)


def test_main_text_frequencies():
    dev = load_device(DEVICE_FILE, 1)
    qa, qb = dev.transmons["qa"], dev.transmons["qb"]
    assert (qa.f01_GHz, qa.f12_GHz, qb.f01_GHz, qb.f12_GHz) == pytest.approx((6.347, 5.980, 6.750, 6.404))
    assert (qa.f12_GHz - qb.f01_GHz) * 1e3 == pytest.approx(-770.0)


def test_frame_of_qb_drive_puts_qb_on_resonance():
    dev = load_device(DEVICE_FILE, 1)
    qb = driven_transmon(dev, "qb", "qb", 3).energies / TWO_PI * 1e3
    assert qb[:2] == pytest.approx([0.0, 0.0], abs=1e-9)
    assert qb[2] == pytest.approx(-346.0)


def test_supplement_anharmonicity_is_selectable():
    dev = load_device(DEVICE_FILE, 1, {"transmons": {"qa": {"anharmonicity_MHz": -357.0}}})
    assert dev.transmons["qa"].f12_GHz == pytest.approx(5.990)
    assert dev.delta_MHz() == pytest.approx(57.0)  # delta involves only Q_a's f01


def test_couplings_of_qa_drive_from_table_and_qb_drive_from_rabi_ratios():
    dev = load_device(DEVICE_FILE, 1)
    assert dev.lambdas("qa", "qa", 3) == pytest.approx([1.0, 2.4])
    assert dev.lambdas("qa", "qb", 3) == pytest.approx([0.5, 1.2])
    assert dev.lambdas("qb", "qb", 3) == pytest.approx([0.90, 1.25])
    assert dev.lambdas("qb", "qa", 3) == pytest.approx([1.0, 1.42])


def test_qb_drive_couplings_configurable():
    over = {"drives": {"qb": {"couplings": {"qa": [0.3, 0.6], "qb": [1.0, 1.4]}}}}
    dev = load_device(DEVICE_FILE, 1, over)
    assert dev.lambdas("qb", "qa", 3) == pytest.approx([0.3, 0.6])


def test_higher_levels_continue_harmonic_scaling():
    dev = load_device(DEVICE_FILE, 1)
    lam = dev.lambdas("qa", "qa", 5)
    assert lam[2] == pytest.approx(2.4 * np.sqrt(3 / 2))
    assert lam[3] == pytest.approx(2.4 * np.sqrt(3 / 2) * np.sqrt(4 / 3))
    f = dev.transmons["qa"].level_frequencies_GHz(4)
    assert f[3] - f[2] == pytest.approx(6.347 - 2 * 0.367)  # Duffing: f23 = f01 + 2 Delta
