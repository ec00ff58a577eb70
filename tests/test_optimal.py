"""Optimal pulses (control.optimal): exact gradients, the pulse as played, QuTiP cross-check, optimisation."""

from pathlib import Path

import numpy as np
import pytest
import qutip
import yaml

from wahwah.control import optimal
from wahwah.control.gates import gate_errors
from wahwah.control.landscape import drag_seed, make_panel, train_leakage
from wahwah.physics.batched import fast_propagators
from wahwah.physics.device import load_device
from wahwah.physics.propagate import held_step_ns, node_times, reference_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples, area_amplitude, sampled_waveform, zero_order_hold

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
RATE = CONFIG["pulses"]["sample_rate_GSps"]
SETTINGS = {**CONFIG["optimal"], "basis": 6, "random_starts": 0, "max_iterations": 40}


def panel(theta="pi", n_phases=24, dt_ns=None):
    numerics = {**CONFIG["numerics"], **({"dt_ns": dt_ns} if dt_ns else {})}
    return make_panel(load_device(str(ROOT / CONFIG["device"]), 1), 16.0, theta, CONFIG["pulses"], numerics,
                      {**CONFIG["landscape"], "n_phases": n_phases})


def drag(pan):
    x, beta = drag_seed(pan)
    shape = pan.shape(0.0, 0.0, beta)
    return shape, x * area_amplitude(shape, pan.theta, pan.lambda1)


@pytest.mark.parametrize("rate", [RATE, None], ids=["played", "continuous"])
def test_gradient_matches_central_differences(rate):
    """The GRAPE gradient (eigendecomposition derivative, forward/backward products) is exact."""
    pan = panel()
    obj = optimal.Objective(pan, 4, 45.0 / MHZ_PER_RAD_NS, 1.0, 16.0, rate)  # tight bound: the penalty is on
    x = obj.project(*drag(pan)) + 0.05 * np.random.default_rng(0).standard_normal(8)
    t = obj.terms(x)
    assert t["penalty"] > 0
    eps = 1e-6
    fd = np.array([(obj.terms(x + eps * e)["value"] - obj.terms(x - eps * e)["value"]) / (2 * eps)
                   for e in np.eye(len(x))])
    assert np.max(np.abs(fd - t["grad"])) <= 1e-6 * np.max(np.abs(t["grad"]))
    # the objective's parts are the engine's: the train of landscape.train_leakage, gates.gate_errors
    q = optimal.quality(pan, obj.pulse(x), 1.0, rate)
    assert t["max_P2b"] == pytest.approx(q["max_P2b"], rel=1e-10)
    assert t["gate_error"] == pytest.approx(q["gate_error"], rel=1e-9)
    assert t["surrogate"] <= t["max_P2b"] <= t["surrogate"] * pan.n_phases ** (1 / 16)


def test_held_pulse_is_exact_on_aligned_steps():
    """A zero-order-held pulse is constant on the sample-aligned Magnus steps: no dt dependence left."""
    pan = panel()
    shape, amplitude = drag(pan)
    assert held_step_ns(16.0, 0.2, 1.0) == pytest.approx(0.2) and held_step_ns(16.0, 0.3, 1.0) == pytest.approx(0.25)
    with pytest.raises(ValueError, match="whole number of samples"):
        held_step_ns(16.5, 0.2, 1.0)
    u = []
    for dt in (0.5, 0.1):
        times, h = node_times(16.0, held_step_ns(16.0, dt, RATE))
        wi, wq = (amplitude * e[None] for e in shape.unit_envelopes(zero_order_hold(times, RATE)))
        u.append(fast_propagators(pan.op_b, wi, wq, h))
    assert np.max(np.abs(u[0] - u[1])) < 1e-12
    t = np.linspace(-1.0, 17.0, 721)
    held = HeldSamples.from_waveform(sampled_waveform(shape, amplitude, RATE), RATE)
    inside = (t >= 0) & (t < 16.0)
    for h_e, s_e in zip(held.unit_envelopes(t), shape.unit_envelopes(zero_order_hold(t, RATE))):
        assert np.allclose(h_e[inside], amplitude * s_e[inside], rtol=0, atol=1e-12) and not h_e[~inside].any()
    coarse, fine = (optimal.quality(panel(dt_ns=dt), shape, amplitude, RATE) for dt in (0.5, 0.1))
    assert abs(coarse["max_P2b"] - fine["max_P2b"]) < 1e-12 and abs(coarse["gate_error"] - fine["gate_error"]) < 1e-12


@pytest.fixture(scope="module")
def optimum():
    """A small optimum (6 terms, 40 iterations) of the pi pulse at 16 ns, bias point 1, from DRAG."""
    pan = panel()
    return pan, optimal.optimise(pan, SETTINGS, {"DRAG": drag(pan)}, RATE)


def test_optimum_beats_drag_as_played(optimum):
    pan, best = optimum
    shape, amplitude = drag(pan)
    start = optimal.quality(pan, shape, amplitude, RATE)
    assert best.max_P2b < 1e-3 * start["max_P2b"] and best.gate_error < start["gate_error"]
    assert best.peak_MHz <= 1.01 * SETTINGS["max_amplitude_MHz"]
    assert np.all(best.pulse.unit_envelopes(np.array([0.0, 16.0]))[0] == pytest.approx(0.0, abs=1e-12))


@pytest.mark.parametrize("played", [True, False], ids=["played", "continuous"])
def test_qutip_propagator_agrees_on_p2b_and_gate_error(optimum, played):
    """The optimum re-simulated by QuTiP's ODE solver (qutip.propagator, i.e. sesolve per basis state, tight
    tolerances): P2b and gate error within 1e-6, its samples held (as played) and the continuous series."""
    pan, best = optimum
    pulse = HeldSamples.from_waveform(best.waveform, RATE) if played else best.pulse
    ours = optimal.quality(pan, best.pulse, 1.0, RATE if played else None)
    u = {}
    for name in ("op_a", "op_b"):
        op = getattr(pan, name)
        u[name] = reference_propagator(*(qutip.Qobj(m) for m in (op.h0, op.hx, op.hy)), pulse, 1.0)
    p2 = train_leakage(pan, u["op_b"][None])[0]
    assert abs(p2.max() - ours["max_P2b"]) < 1e-6
    assert abs(gate_errors(u["op_a"], pan.theta) - ours["gate_error"]) < 1e-6


def test_amplitude_bound_below_drags_peak_holds():
    """A bound of 40 MHz, below DRAG's 51.6 MHz peak: the optimum keeps to it (soft: within 0.5 %) and still
    removes most of DRAG's leakage."""
    pan = panel()
    shape, amplitude = drag(pan)
    assert optimal.peak_MHz(optimal.played(shape, amplitude, RATE)[0]) > 50.0
    best = optimal.optimise(pan, {**SETTINGS, "max_amplitude_MHz": 40.0, "max_iterations": 60}, {"DRAG": (shape, amplitude)},
                            RATE)
    assert best.peak_MHz <= 40.0 * 1.005
    assert best.max_P2b < 1e-3 * optimal.quality(pan, shape, amplitude, RATE)["max_P2b"]
