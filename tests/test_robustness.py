"""AWG model (physics/awg) and the robustness experiment: limits, exact identities, equivalences."""

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import solve_ivp

from wahwah.config.devicefile import load_device_file
from wahwah.control.landscape import envelopes, leakage, make_panel
from wahwah.control.speed_map import detuned
from wahwah.experiments.robustness import (FAMILIES, gate_error, max_P2b, noisy_max_P2b, robustness, slot_envelopes,
                                           width)
from wahwah.physics.awg import AWG, lsb, node_envelopes, played, quantise, samples, step_response
from wahwah.physics.device import resolve
from wahwah.physics.model import driven_transmon, f12_shift, frame_shifted
from wahwah.physics.parameters import with_parameters
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, Shape, area_amplitude

from conftest import DEVICE_FILE

PULSES = {"sigma_over_tg": 0.25, "edge_offset": False, "sample_rate_GSps": 1.0}
NUMERICS = {"levels": 4, "dt_ns": 0.2}
PROBE = {"n_phases": 40, "n_pulses": 4, "buffer_ns": 2.0, "beta_start_ns": 0.5, "max_gate_error": 1e-2,
         "calibration_tol": 1e-7, "max_iterations": 40}
WAHWAH = Shape(16.0, 0.9, 12.5, 0.9, sigma_ns=4.0)  # Table S3, bias point 1, pi


@pytest.fixture(scope="module")
def panel(device):
    return make_panel(device, 16.0, "pi", PULSES, NUMERICS, PROBE)


@pytest.fixture(scope="module")
def amplitude(panel):
    return area_amplitude(WAHWAH, THETAS["pi"], panel.lambda1)


def probe(panel, amplitude, awg):
    env = slot_envelopes(panel, WAHWAH, amplitude, awg)
    return max_P2b(panel, env), gate_error(panel, env)


def test_fast_clock_many_bits_wide_filter_converge_to_the_analytic_pulse(panel, amplitude):
    exact = np.array(probe(panel, amplitude, None))
    diffs = np.array([np.abs(np.array(probe(panel, amplitude, AWG(rate, "first_order", 1e7, 24))) - exact)
                      for rate in (1.0, 10.0, 100.0, 400.0)])
    assert np.all(np.diff(diffs, axis=0) < 0)  # (first order in the clock period once it is finer than dt)
    assert np.all(diffs[-1] < 1e-4 * exact)


def test_zero_order_hold_preserves_the_pulse_area(amplitude):
    awg = AWG(1.0)
    x = samples(WAHWAH, amplitude, awg)
    oi, _, h = node_envelopes(WAHWAH, amplitude, awg, 18.0, 0.2)  # two Gauss nodes per step: exact for the hold
    assert np.sum(oi) * h / 2 == pytest.approx(np.sum(x[0]) / awg.sample_rate_GSps, rel=1e-12)
    assert np.sum(x[0]) == pytest.approx(amplitude * WAHWAH.area(), rel=2e-3)  # midpoint rule of the envelope


def test_quantisation_error_is_at_most_half_an_lsb():
    x = np.linspace(-1.0, 1.0, 100001)
    for bits in (2, 8, 14):
        q = quantise(x, bits, 1.0)
        assert np.max(np.abs(q - x)) <= lsb(bits, 1.0) / 2 * (1 + 1e-12)
        assert len(np.unique(q)) == 2 ** bits - 1
    assert quantise([3.0], 8, 1.0)[0] == 1.0  # clipped at full scale


def test_default_full_scale_is_the_largest_sample(amplitude):
    x = samples(WAHWAH, amplitude, AWG(1.0, bits=8))
    assert np.max(np.abs(x)) == pytest.approx(np.max(np.abs(samples(WAHWAH, amplitude, AWG(1.0)))), rel=1e-12)


def test_first_order_step_response_and_ode():
    tau = 1.0 / (2 * np.pi * 0.1)  # 100 MHz
    awg = AWG(1.0, "first_order", 100.0)
    t = np.linspace(0.05, 30.0, 200)
    assert np.allclose(played(np.ones((2, 40)), awg, t)[0], 1 - np.exp(-t / tau), atol=1e-12)
    x = np.random.default_rng(1).normal(size=(2, 12))
    sol = solve_ivp(lambda s, y: (x[0][min(int(s), 11)] * (s < 12) - y) / tau, (0, 20), [0.0], t_eval=t[t < 20],
                    max_step=0.01, rtol=1e-10, atol=1e-12)
    assert np.allclose(played(x, awg, sol.t)[0], sol.y[0], atol=1e-6)


def test_gaussian_filter_half_power_at_the_bandwidth_and_keeps_the_area():
    f3, rate = 100.0, 1.0
    t = np.linspace(-20, 20, 40001)
    impulse = np.gradient(step_response(t, "gaussian", f3), t)
    f = 1e-3 * f3
    h = np.abs(np.trapezoid(impulse * np.exp(-2j * np.pi * f * t), t))
    assert h == pytest.approx(1 / np.sqrt(2), rel=1e-6)
    x = np.random.default_rng(2).normal(size=(2, 8))
    tt = np.linspace(-15, 25, 8001)
    assert np.trapezoid(played(x, AWG(rate, "gaussian", f3), tt)[0], tt) == pytest.approx(x[0].sum(), rel=1e-9)


def test_bad_awg_settings_are_refused():
    for kwargs, key in (({"bandwidth_MHz": -1.0}, "bandwidth_MHz"), ({"bits": 0}, "bits"),
                        ({"filter": "rc"}, "filter")):
        with pytest.raises(ValueError, match=key):
            AWG(1.0, **kwargs)


def test_f12_shift_is_the_delta_offset_parameter(device):
    raw = load_device_file(DEVICE_FILE)
    moved = resolve(with_parameters(raw, {"delta_offset_MHz": 5.0}), 1)
    op = driven_transmon(device, "qb", "qa", 4)
    assert np.allclose(frame_shifted(op, f12_shift(4, 5.0)).energies, driven_transmon(moved, "qb", "qa", 4).energies,
                       atol=1e-9)
    assert moved.delta_MHz() == pytest.approx(device.delta_MHz() + 5.0)


def test_noise_member_is_a_qb_frequency_shift(device, panel, amplitude):
    dw = 2 * np.pi * 3e-3  # 3 MHz
    shifted = make_panel(detuned(device, device.delta_MHz() + 3.0), 16.0, "pi", PULSES, NUMERICS, PROBE)
    env = slot_envelopes(panel, WAHWAH, amplitude, None)
    assert noisy_max_P2b(panel, env, [dw], [1.0]) == pytest.approx(max_P2b(shifted, env), rel=1e-9)
    assert noisy_max_P2b(panel, env, [0.0], [1.0]) == pytest.approx(max_P2b(panel, env), rel=1e-12)


def test_width_edges_of_a_known_curve():
    (low, high), (offsets, values) = width(lambda x: 1e-3 * ((x - 0.5) / 2.0) ** 2, 1e-3, 10.0, 0.5)
    assert low == pytest.approx(-1.5, abs=1e-3) and high == pytest.approx(2.5, abs=1e-3)
    assert len(offsets) == len(values) == 41
    (low, high), _ = width(lambda x: 1.0, 1e-3, 2.0, 0.5)
    assert np.isnan(low) and np.isnan(high)
    (low, high), _ = width(lambda x: 0.0, 1e-3, 2.0, 0.5)
    assert (low, high) == (-2.0, 2.0)  # never fails: capped at the scan's range


def test_robustness_rows_reproduce_the_landscape_and_the_gate_is_blind_to_qb(device, panel, amplitude):
    a_mhz = amplitude * MHZ_PER_RAD_NS
    tables = {"optima": pd.DataFrame([{"bias_point": 1, "tg_ns": 16.0, "theta": "pi", "Am_opt": 0.9,
                                       "fm_MHz_opt": 12.5, "beta_ns_opt": 0.9, "A_theta_MHz_opt": a_mhz}])}
    settings = {"bias_point": 1, "families": ["wahwah"], "thetas": ["pi"], "delta_error_MHz": 5.0,
                "amplitude_error": 0.02, "max_P2b": 1e-3, "width": {"max_MHz": 2.0, "step_MHz": 1.0},
                "awg": {"sample_rate_GSps": None, "filter": "first_order", "bandwidth_MHz": 100.0, "bits": [8],
                        "full_scale_MHz": None}}
    rows, scan = robustness(device, tables, settings, [16.0], PULSES, NUMERICS, PROBE,
                            {"t_max_us": 1.0, "quadrature_tol": 1e-3})
    by = {(r.case, r.value): r for r in rows.itertuples()}
    nominal = by[("nominal", 0.0)]
    p2b, _ = leakage(panel, envelopes(panel, [0.9], [12.5]), [amplitude], [0.9])
    assert nominal.max_P2b == pytest.approx(p2b[0], rel=1e-6)  # the slot train is the landscape's train
    analytic = rows[rows.case == "analytic"].iloc[0]
    assert (analytic.max_P2b, analytic.gate_error) == (nominal.max_P2b, nominal.gate_error)
    for case in (("delta", -5.0), ("delta", 5.0)):
        assert by[case].gate_error == nominal.gate_error  # Q_a does not see Q_b's frequencies
    assert by[("amplitude", 0.02)].gate_error > nominal.gate_error
    assert set(rows.case) == {"nominal", "delta", "amplitude", "qb_noise", "width", "analytic", "zoh", "lowpass",
                              "bits8", "all"}
    assert len(scan) == 5


def test_drag_family_reads_the_calibrated_gates_row(device, panel):
    drag = Shape(16.0, 0.0, 0.0, 0.7, sigma_ns=4.0)
    amp = area_amplitude(drag, THETAS["pi"], panel.lambda1)
    row = {"bias_point": 1, "tg_ns": 16.0, "theta": "pi", "target": "qa", "envelope": "drag", "sigma_ns": 4.0,
           "edge_offset": False, "beta_ns": 0.7, "A_theta_MHz": amp * MHZ_PER_RAD_NS}
    gates = pd.DataFrame([{**row, "parameters": "paper", "beta_ns": 0.6}, {**row, "parameters": "calibrated"}])
    shape, a = FAMILIES["drag"].pulse(gates, 1, 16.0, "pi", PULSES)
    assert (shape, a) == (drag, pytest.approx(amp))
    p2b, _ = leakage(panel, envelopes(panel, [0.0], [0.0]), [amp], [0.7])
    assert max_P2b(panel, slot_envelopes(panel, shape, a, None)) == pytest.approx(p2b[0], rel=1e-9)
    with pytest.raises(ValueError, match="0 rows"):
        FAMILIES["drag"].pulse(gates, 1, 20.0, "pi", PULSES)
