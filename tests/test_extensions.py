"""Issue 20 §2: the device model's optional physics (``extensions``): validation, and each switch's physics."""

import dataclasses

import numpy as np
import pytest

from wahwah.config.configtools import ConfigError
from wahwah.config.devicefile import load_device_file
from wahwah.physics.awg import AWG, Distorted
from wahwah.physics.device import TWO_PI, Extensions, resolve
from wahwah.physics.extensions import (bus_coupling_MHz, bus_exchange, coupled_pair, line_shape,
                                       lorentzian_slope_per_GHz, pair_propagator, spectral_propagator,
                                       transition_envelopes)
from wahwah.physics.model import driven_transmon, two_transmon_operators
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import HeldSamples, Shape, sampled_waveform

DEVICE = "config/devices/vesterinen2014.yaml"
LEVELS = 3


def device(extensions=None, **qb):
    overrides = {} if extensions is None else {"extensions": extensions}
    if qb:
        overrides["bias_points"] = {1: {"qb": qb}}
    return resolve(load_device_file(DEVICE, overrides), 1)


# --- validation ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("extensions, key, words", [
    ({"bus_coupling": 2.0}, "extensions.bus_coupling", "unknown key"),
    ({"line_bandwidth_GHz": 0.3}, "extensions.line_bandwidth_GHz", "line_bandwidth_MHz"),  # wrong unit
    ({"line_bandwidth_MHz": -50.0}, "extensions.line_bandwidth_MHz", "must be > 0"),
    ({"bus_coupling_MHz": "2 MHz"}, "extensions.bus_coupling_MHz", "expected number"),
    ({"line_filter": "butterworth"}, "extensions.line_filter", "allowed values"),
    ({"coupling_slopes_per_GHz": {"qc": {"qa": [0.1]}}}, "extensions.coupling_slopes_per_GHz.qc", "no drive"),
    ({"coupling_slopes_per_GHz": {"qa": {"qz": [0.1]}}}, "extensions.coupling_slopes_per_GHz.qa.qz", "no transmon"),
])
def test_bad_extension_is_one_line_error_naming_file_and_key(extensions, key, words):
    with pytest.raises(ConfigError) as err:
        load_device_file(DEVICE, {"extensions": extensions})
    message = str(err.value)
    assert "\n" not in message and DEVICE in message and f"key '{key}'" in message and words in message


def test_defaults_leave_the_supplement_model_unchanged():
    raw = load_device_file(DEVICE)
    assert "extensions" not in raw  # the mapping (and whatever is written from it) is unchanged
    assert resolve(raw, 1).extensions == Extensions() and Extensions().active == ()
    explicit = resolve(load_device_file(DEVICE, {"extensions": {}}), 1).extensions
    assert explicit == Extensions() and explicit.active == ()
    on = device({"bus_coupling_MHz": 1.0, "line_bandwidth_MHz": 200.0,
                 "coupling_slopes_per_GHz": {"qa": {"qb": [0.0, 0.5]}}}).extensions
    assert on.active == ("bus", "line", "slopes")


# --- bus exchange ----------------------------------------------------------------------------------------

def test_zero_bus_coupling_is_the_product_model():
    d = device()
    h0, hx, hy = coupled_pair(d, "qa", LEVELS)
    q0, qx, qy = (o.full() for o in two_transmon_operators(d, "qa", LEVELS))
    assert np.array_equal(h0, q0) and np.array_equal(hx, qx) and np.array_equal(hy, qy)
    shape = Shape(16.0, beta_ns=0.5, edge_offset=True)
    u = pair_propagator(h0, hx, hy, shape, 0.2, 0.1)
    ua, ub = (pulse_propagator(driven_transmon(d, k, "qa", LEVELS), shape, 0.2, 0.1) for k in ("qa", "qb"))
    assert np.allclose(u, np.kron(ua, ub), atol=1e-12)


def index(la: int, lb: int) -> int:
    return la * LEVELS + lb


def test_bus_coupling_opens_the_avoided_crossing_and_swaps_at_resonance():
    j = 4.0  # MHz
    f12_equal = 1e3 * (6.347 - 6.750)  # Q_b's anharmonicity putting its f12 on Q_a's f01: delta = 0
    d = device({"bus_coupling_MHz": j}, anharmonicity_MHz=f12_equal)
    assert abs(d.delta_MHz()) < 1e-9
    h0 = coupled_pair(d, "qa", LEVELS)[0]
    pair = [index(1, 1), index(0, 2)]
    # the |1a1b>, |0a2b> block: degenerate, coupled by sqrt2 J; splitting 2 sqrt2 J (other states >= 400 MHz away)
    two = [index(2, 0), index(1, 1), index(0, 2)]  # H_J conserves the excitation number: its 2-excitation block
    w = np.linalg.eigvalsh(h0[np.ix_(two, two)])
    e0 = np.real(h0[pair[0], pair[0]])
    near = np.sort(w[np.abs(w - e0) < TWO_PI * 1e-3 * 20])
    assert len(near) == 2
    assert np.isclose((near[1] - near[0]) / (TWO_PI * 1e-3), 2 * np.sqrt(2) * j, rtol=2e-3)
    # full swap |1a1b> -> |0a2b> after t = pi / (2 sqrt2 J)
    t_swap = np.pi / (2 * np.sqrt(2) * TWO_PI * 1e-3 * j)
    wv, v = np.linalg.eigh(h0)
    psi = (v * np.exp(-1j * wv * t_swap)) @ v.conj().T[:, pair[0]]
    assert abs(psi[pair[1]]) ** 2 > 0.99
    # off resonance (the paper's delta = 57 MHz) the exchange only dresses |1a1b>: 2 J^2 / delta of |0a2b>
    d = device({"bus_coupling_MHz": j})
    wv, v = np.linalg.eigh(coupled_pair(d, "qa", LEVELS)[0])
    k = np.argmax(np.abs(v[pair[0]]))
    assert np.isclose(np.abs(v[pair[1], k]) ** 2, 2 * j**2 / d.delta_MHz() ** 2, rtol=0.05)


def test_bus_coupling_from_transmon_bus_couplings():
    # J = g^2 / D for two transmons at the same detuning D from the bus
    assert np.isclose(bus_coupling_MHz(80.0, 80.0, 6.16, 6.16, 5.16), 80.0**2 / 1000.0)
    assert np.allclose(bus_exchange(LEVELS, 0.0), 0.0)


# --- line distortion ---------------------------------------------------------------------------------------

def test_line_without_bandwidth_and_its_infinite_bandwidth_limit_are_the_held_pulse():
    shape = Shape(20.0, beta_ns=0.4, edge_offset=True)
    assert line_shape(shape, Extensions()) is shape  # switch off: the pulse itself
    held = HeldSamples.from_waveform(sampled_waveform(shape, 1.0, 1.2), 1.2)
    t = (np.arange(2000) + 0.37) * 0.01  # off the sample edges (held: [k, k+1), the AWG's step: t > 0)
    for a, b in zip(Distorted(shape, AWG(1.2)).unit_envelopes(t), held.unit_envelopes(t)):
        assert np.allclose(a, b, atol=1e-12)  # no filter: exactly the held samples
    op = driven_transmon(device(), "qa", "qa", LEVELS)
    u_held = pulse_propagator(op, held, 0.3, 0.05)
    gaps = []
    for bandwidth in (1e3, 1e5, 1e7):  # the line played over t_g and its tail, the tail's free evolution undone
        played = line_shape(shape, Extensions(line_bandwidth_MHz=bandwidth))
        assert played.tg_ns == pytest.approx(20.0 + 10 / (2 * np.pi * 1e-3 * bandwidth), abs=0.05)
        on_line = dataclasses.replace(op, line=played.awg)
        gaps.append(np.max(np.abs(pulse_propagator(on_line, shape, 0.3, 0.05) - u_held)))
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 1e-4


def test_first_order_line_delays_the_pulse_by_its_time_constant():
    shape = Shape(16.0)
    bandwidth = 150.0  # MHz
    tau = 1.0 / (TWO_PI * 1e-3 * bandwidth)
    played = Distorted(shape, line_shape(shape, Extensions(line_bandwidth_MHz=bandwidth)).awg, window_ns=80.0)
    t = np.linspace(0.0, 80.0, 40001)
    held = HeldSamples.from_waveform(sampled_waveform(shape, 1.0, 1.2), 1.2)
    centroid = lambda x: np.sum(t * x) / np.sum(x)  # noqa: E731
    assert np.isclose(centroid(played.unit_envelopes(t)[0]) - centroid(held.unit_envelopes(t)[0]), tau, rtol=1e-3)


# --- frequency-dependent couplings ---------------------------------------------------------------------------

def test_zero_slopes_are_the_constant_coupling_model():
    shape = Shape(16.0, Am=0.8, fm_MHz=50.0, beta_ns=0.5, edge_offset=True)
    for ext in (None, {"coupling_slopes_per_GHz": {"qa": {"qb": [0.0, 0.0]}}}):
        d = device(ext)
        for k in ("qa", "qb"):
            u = spectral_propagator(d, k, "qa", LEVELS, shape, 0.25, 0.1, phase_rad=0.3)
            ref = pulse_propagator(driven_transmon(d, k, "qa", LEVELS), shape, 0.25, 0.1, phase_rad=0.3)
            assert np.allclose(u, ref, atol=1e-12)


def test_slope_weights_the_spectrum_by_lambda_of_frequency():
    # the envelope each transition sees has the spectrum (lambda + s f) times the pulse's
    shape = Shape(16.0, Am=0.6, fm_MHz=60.0, edge_offset=True)  # continuous (a Q jump's delta kick is not sampled)
    t = np.arange(-24.0, 40.0, 0.01)
    lam, s = np.array([0.5, 1.2]), np.array([0.3, -0.8])
    oi, oq = transition_envelopes(shape, 1.0, lam, s, t)
    f = np.fft.fftfreq(len(t), 0.01)  # GHz; component exp(-2 pi i f t) of Omega
    spectrum = lambda x: np.fft.ifft(x) * len(x)  # noqa: E731  (sum_t x exp(+2 pi i f t))
    base = spectrum(1.0 * (shape.unit_envelopes(t)[0] + 1j * shape.unit_envelopes(t)[1]))
    band = np.abs(f) < 0.3
    for l in range(2):
        seen = spectrum(oi[l] + 1j * oq[l])
        assert np.allclose(seen[band], (lam[l] + s[l] * f[band]) * base[band], atol=2e-3 * np.max(np.abs(base)))


def test_slope_on_the_leakage_transition_acts_as_the_coupling_at_its_frequency():
    # weak drive: |1b> -> |2b> by the Q_a drive is first order in lambda_2(f_c + delta) Omega~(delta)
    shape = Shape(16.0, beta_ns=0.5, edge_offset=True)
    slope = 2.0  # 1/GHz, large so the test can see it
    with_slope = device({"coupling_slopes_per_GHz": {"qa": {"qb": [0.0, slope]}}})
    delta_GHz = 1e-3 * with_slope.delta_MHz()
    lam2 = with_slope.lambdas("qa", "qb", LEVELS)[1]
    shifted = resolve(load_device_file(DEVICE, {"drives": {"qa": {"couplings": {
        "qa": [1.0, 2.4], "qb": [0.5, lam2 + slope * delta_GHz]}}}}), 1)
    amp = 0.01  # rad/ns: P_12 ~ 1e-4, first order
    u = spectral_propagator(with_slope, "qb", "qa", LEVELS, shape, amp, 0.05)
    ref = pulse_propagator(driven_transmon(shifted, "qb", "qa", LEVELS), shape, amp, 0.05)
    p, p_ref = abs(u[2, 1]) ** 2, abs(ref[2, 1]) ** 2
    p_const = abs(pulse_propagator(driven_transmon(with_slope, "qb", "qa", LEVELS), shape, amp, 0.05)[2, 1]) ** 2
    assert abs(p / p_const - 1) > 0.05  # the slope matters
    assert np.isclose(p, p_ref, rtol=1e-2)  # and acts as lambda_2 at f_c + delta


def test_lorentzian_slope_prior():
    # lambda ~ 1 / (f_r - f): a drive below the resonator couples more strongly as f rises
    assert np.isclose(lorentzian_slope_per_GHz(1.2, 7.8181, 6.347), 1.2 / 1.4711)


def test_bad_extension_in_the_run_stops_the_workflow_before_any_result(tmp_path):
    """A negative line bandwidth given as device_overrides: one error naming the device file, the config file
    that set it and the key; nothing written."""
    import yaml
    from smoke import copy_workflow
    from test_workflow import snakemake

    fresh = copy_workflow(tmp_path)
    bad = fresh / "bad.yaml"
    bad.write_text(yaml.safe_dump({"device_overrides": {"extensions": {"line_bandwidth_MHz": -5.0}}}))
    with pytest.raises(Exception, match=r"vesterinen2014\.yaml \(with device_overrides from .*bad\.yaml\): key "
                                         r"'extensions\.line_bandwidth_MHz': got -5\.0; must be > 0"):
        snakemake(fresh, configfiles=[bad])
    assert not (fresh / "results").exists()
