"""Line distortion as a model-comparison variant (issue 20 §2): every pulse site sees the device's drive line,
no line is the supplement's model exactly, the filter's limit is the held samples, the weak-drive leakage
follows the line's spectrum, and the comparison's config accepts ``switch: line`` with a log10 MHz centre."""

import numpy as np
import pytest
import yaml

from wahwah.analysis import model_comparison as mc
from wahwah.analysis.line_sensitivity import with_line
from wahwah.control.gates import calibrate
from wahwah.control.landscape import envelopes, make_panel, propagators
from wahwah.physics.awg import AWG, Distorted, on_line
from wahwah.physics.decoherence import Noise
from wahwah.physics.device import resolve
from wahwah.physics.model import driven_transmon
from wahwah.physics.parameters import PARAMETERS, with_parameters
from wahwah.physics.propagate import pulse_propagator, untail
from wahwah.physics.pulses import HeldSamples, Shape, sampled_waveform
from wahwah.physics.superop import open_transmon, pulse_superop

from conftest import DEVICE_FILE, ROOT, config_error

LEVELS, DT = 3, 0.1
BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE["device"] = str(DEVICE_FILE)


@pytest.fixture(scope="module")
def raw(run_raw):
    return run_raw[1]


def ops(raw, bandwidth_MHz, drive="qa"):
    device = resolve(with_line(raw, bandwidth_MHz), 1)
    return device, driven_transmon(device, "qa", drive, LEVELS), driven_transmon(device, "qb", drive, LEVELS)


def test_no_line_is_the_supplement_model_exactly(raw):
    device, op_a, _ = ops(raw, None)
    assert op_a.line is None and device.extensions.active == ()
    shape = Shape(16.0, beta_ns=0.6, sigma_ns=4.0)
    plain = driven_transmon(resolve(raw, 1), "qa", "qa", LEVELS)
    assert np.array_equal(pulse_propagator(op_a, shape, 0.3, DT), pulse_propagator(plain, shape, 0.3, DT))


def test_every_pulse_site_plays_the_line_and_its_limit_is_the_held_samples(run_raw, raw):
    run, _ = run_raw
    shape = Shape(16.0, beta_ns=0.6, sigma_ns=4.0)
    _, op_a, op_b = ops(raw, 100.0)
    assert op_a.line == AWG(1.2, "first_order", 100.0)
    plain = driven_transmon(resolve(raw, 1), "qb", "qa", LEVELS)
    played = on_line(shape, op_b.line, DT)  # t_g and the filter's tail (10 time constants), then the tail undone
    assert isinstance(played, Distorted) and played.tg_ns == pytest.approx(16.0 + 10 / (2 * np.pi * 0.1), abs=DT)
    by_hand = untail(plain, op_b.line, 16.0, DT) @ pulse_propagator(plain, played, 0.3, DT)
    assert np.allclose(pulse_propagator(op_b, shape, 0.3, DT), by_hand, atol=1e-13)  # propagate
    panel = make_panel(resolve(with_line(raw, 100.0), 1), 16.0, "pi", run["pulses"], {**run["numerics"], "dt_ns": DT},
                       {**run["landscape"], "dt_ns": DT})
    env = envelopes(panel, [0.0], [0.0])
    assert np.allclose(propagators(panel.op_b, env, [0], [0.3], [0.6])[0], by_hand, atol=1e-12)  # landscape
    noise = Noise(T1_ns=1e15, T1_21_ns=1e15, gamma_phi=0.0, sigma=0.0)
    sop = pulse_superop(open_transmon(op_b, noise, np.zeros(1)), shape, 0.3, DT)[0]  # superoperators
    assert np.allclose(sop, np.kron(by_hand.conj(), by_hand), atol=1e-9)
    # a line much faster than the clock is the held samples (the AWG's sample-and-hold), not the analytic pulse;
    # t_g = 20 ns is 24 whole samples, and the Magnus steps divide each (the held pulse is exact on them)
    long, step = Shape(20.0, beta_ns=0.6, sigma_ns=5.0), 1.0 / 1.2 / 8
    _, _, op_fast = ops(raw, 1e10)  # tail 1.6e-7 ns: the steps still end on the sample edges to 1e-9 ns
    held = pulse_propagator(driven_transmon(resolve(raw, 1), "qb", "qa", LEVELS),
                            HeldSamples.from_waveform(sampled_waveform(long, 1.0, 1.2), 1.2), 0.3, step)
    fast = pulse_propagator(op_fast, long, 0.3, step * (1 + 1e-6))
    assert np.max(np.abs(fast - held)) < 1e-5
    assert np.max(np.abs(fast - pulse_propagator(driven_transmon(resolve(raw, 1), "qb", "qa", LEVELS), long, 0.3,
                                                  step))) > 1e-3


def leak_per_pulse(raw, bandwidth_MHz, lambda2_b):
    raw = with_parameters(with_line(raw, bandwidth_MHz), {"lambda2_b": lambda2_b})
    device, op_a, op_b = ops(raw, bandwidth_MHz)
    lam = float(device.lambdas("qa", "qa", LEVELS)[0])
    gate = calibrate(op_a, Shape(16.0, beta_ns=0.6, sigma_ns=4.0), np.pi, lam, DT, fix_beta=True)
    return float(abs(pulse_propagator(op_b, gate.shape, gate.amplitude, DT)[2, 1]) ** 2), gate, device


def spectrum(shape, f_MHz, line=None):
    played = on_line(shape, line, 0.01)
    t = np.linspace(0.0, played.tg_ns, 16001)
    i, q = played.unit_envelopes(t)
    return abs(np.trapezoid((i + 1j * q) * np.exp(2j * np.pi * 1e-3 * f_MHz * t), t))


def test_weak_drive_leakage_falls_as_the_line_cuts_the_spectrum_at_delta(raw):
    """Q_b's 1-2 line sits delta above Q_a's carrier; for a weak coupling its 1 -> 2 probability per (A-recalibrated)
    Q_a pi pulse is |lambda2 A F(delta)|^2 (F the spectrum of the pulse it sees, its tail included): a low-pass
    line lowers it by about |H(delta)|^2. (Cutting the tail at t_g would leave a jump that gives the weight back.)"""
    p0, g0, device = leak_per_pulse(raw, None, 0.05)
    p1, g1, _ = leak_per_pulse(raw, 100.0, 0.05)
    delta = device.delta_MHz()
    line = AWG(1.2, "first_order", 100.0)
    predicted = (spectrum(g1.shape, delta, line) * g1.amplitude / (spectrum(g0.shape, delta) * g0.amplitude)) ** 2
    assert p1 < 0.85 * p0  # the line lowers the leakage, by about |H(delta)|^2 = 1 / (1 + (delta / f_3dB)^2)
    assert p1 / p0 == pytest.approx(predicted, rel=0.02)
    assert p1 / p0 == pytest.approx(1 / (1 + (delta / 100.0) ** 2), rel=0.1)


def test_line_parameter_writes_the_bandwidth_on_a_log_axis(raw):
    p = PARAMETERS["log10_line_bandwidth_MHz"]
    assert p.read(raw) == np.inf  # no line
    out = with_parameters(raw, {"log10_line_bandwidth_MHz": 2.0})
    assert out["extensions"]["line_bandwidth_MHz"] == pytest.approx(100.0) and p.read(out) == pytest.approx(2.0)
    assert resolve(out, 1).extensions.line_bandwidth_MHz == pytest.approx(100.0)
    assert mc.SWITCHES["line"][0] == "log10_line_bandwidth_MHz"


def test_comparison_accepts_the_line_variant(tmp_path):
    from wahwah.config.configtools import deep_merge
    from wahwah.config.runconfig import validate_run_config

    change = {"inference": {"model_comparison": {"variants": [{"name": "line", "switch": "line", "centre": 2.0,
                                                              "width": 0.5}]}}}
    files = [tmp_path / "config.yaml", tmp_path / "user.yaml"]
    files[0].write_text(yaml.safe_dump(BASE))
    files[1].write_text(yaml.safe_dump(change))
    run, _ = validate_run_config(deep_merge(BASE, change), [str(f) for f in files])
    mc.check_config(run, [str(f) for f in files])  # no error


@pytest.mark.parametrize("centre", [0.0, -2.0, 5.0])
def test_comparison_refuses_a_bad_line_bandwidth(tmp_path, centre):
    change = {"inference": {"model_comparison": {"variants": [{"name": "line", "switch": "line", "centre": centre,
                                                              "width": 0.5}]}}}
    msg = config_error(tmp_path, BASE, change, mc.check_config)
    assert "user.yaml" in msg and "inference.model_comparison.variants[0].centre" in msg and "10 MHz" in msg
    assert "\n" not in msg


def test_calibrate_cli_needs_a_centre_for_the_line(raw):
    from wahwah.cli.calibrate import parse_extensions
    from wahwah.config.configtools import ConfigError

    assert parse_extensions(["log10_line_bandwidth_MHz:0.5:2"], raw) == [
        {"name": "line", "switch": "line", "width": 0.5, "centre": 2.0}]
    with pytest.raises(ConfigError) as err:  # a device without a line has no finite log10 bandwidth
        parse_extensions(["log10_line_bandwidth_MHz:0.5"], raw)
    assert "--extension" in str(err.value) and "\n" not in str(err.value)


def test_pair_leakage_check_plays_the_same_line(run_raw, raw):
    from wahwah.experiments import bus
    from wahwah.experiments.observables import Setup

    run, _ = run_raw
    setup = Setup(run["pulses"], run["numerics"], run["stroboscopic"], run["landscape"])
    out = bus.qb_leakage_per_qa_pulse(setup, resolve(with_line(raw, 100.0), 1))
    for theta in ("pi", "pi2"):  # J = 0: the pair is the product model, line and all
        assert out[f"qb_leak_per_qa_drag_{theta}_pair"] == pytest.approx(out[f"qb_leak_per_qa_drag_{theta}_product"],
                                                                         abs=1e-9)
