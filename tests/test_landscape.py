"""Leakage landscapes (Fig. S3) and the Wah-Wah optimiser: numerics and physics."""

from pathlib import Path

import numpy as np
import pytest
import qutip
import yaml

from wahwah.config.configtools import ConfigError
from wahwah.physics.device import load_device
from wahwah.control.gates import calibrate
from wahwah.control.landscape import (MHZ_PER_RAD_NS, envelopes, evaluate, grid_axes, landscape, make_panel,
                              propagators)
from wahwah.control.optima import optimum_row
from wahwah.physics.propagate import chain, pulse_propagator, reference_propagator, step_propagators, with_phase
from wahwah.physics.pulses import THETAS
from wahwah.config.runconfig import table_key, validate_run_config
from wahwah.control.landscape import INITIAL_STATES
from wahwah.physics.propagate import embed, train_propagators

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
DEVICE = str(ROOT / CONFIG["device"])
SETTINGS = {**CONFIG["landscape"], "n_Am": 11, "n_fm": 11, "optimiser_starts": 2, "optimiser_max_evals": 60}
TABLE = {table_key(r): r for r in CONFIG["pulses"]["table"]}


def panel(bias=1, tg=16.0, theta="pi", **settings):
    device = load_device(DEVICE, bias)
    return make_panel(device, tg, theta, CONFIG["pulses"], CONFIG["numerics"], {**SETTINGS, **settings})


def drag_leakage(pan) -> float:
    """max_phi P2b of the DRAG pulse by the foundation's route: gates.calibrate, pulse_propagator, strobe."""
    gate = calibrate(pan.op_a, pan.shape(0.0, 0.0, pan.beta_start_ns), pan.theta, pan.lambda1, pan.dt_ns,
                     tol=pan.tol)
    u_b = pulse_propagator(pan.op_b, gate.shape, gate.amplitude, pan.dt_ns)
    trains = train_propagators(u_b, pan.op_b, pan.phases, pan.n_pulses, pan.buffer_ns)
    return float(np.max(np.abs((trains @ embed(INITIAL_STATES["qb"], pan.op_b.levels))[:, 2]) ** 2))


def test_drive_phase_is_a_frame_rotation():
    pan = panel()
    shape = pan.shape(0.9, 12.5, 0.9)
    amplitude = 2.4  # rad/ns, a strong Wah-Wah pulse
    rng = np.random.default_rng(7)
    u0 = pulse_propagator(pan.op_b, shape, amplitude, pan.dt_ns)
    for phi in rng.uniform(0, 2 * np.pi, 3):
        direct = chain(step_propagators(pan.op_b, shape, amplitude, pan.dt_ns, phase_rad=phi))
        assert np.max(np.abs(with_phase(u0, phi) - direct)) < 1e-12
    phi = float(rng.uniform(0, 2 * np.pi))
    ops = [qutip.Qobj(m) for m in (pan.op_b.h0, pan.op_b.hx, pan.op_b.hy)]
    reference = reference_propagator(*ops, shape, amplitude, phase_rad=phi)
    assert np.max(np.abs(with_phase(u0, phi) - reference)) < 1e-6


def test_batched_propagators_match_single_pulses():
    pan = panel()
    points = [(0.0, 0.0, 0.6), (0.9, 12.5, 0.9), (-0.8, 17.5, 0.2), (0.5, 80.0, 1.2)]
    env = envelopes(pan, [p[0] for p in points], [p[1] for p in points])
    amps = env.first_estimate * 1.01
    for op in (pan.op_a, pan.op_b):
        batch = propagators(op, env, np.arange(len(points)), amps, [p[2] for p in points])
        for k, (am, fm, beta) in enumerate(points):
            assert np.max(np.abs(batch[k] - pulse_propagator(op, pan.shape(am, fm, beta), amps[k], pan.dt_ns))) < 1e-12


@pytest.mark.parametrize("theta", ["pi", "pi/2"])
def test_fast_calibration_matches_gates_calibrate(theta):
    pan = panel(theta=theta)
    points = [(0.0, 0.0), (0.9, 12.5), (-0.8, 17.5), (0.5, 60.0)]
    fast = evaluate(pan, [p[0] for p in points], [p[1] for p in points], np.ones(4), np.full(4, pan.beta_start_ns))
    for k, (am, fm) in enumerate(points):
        slow = calibrate(pan.op_a, pan.shape(am, fm, pan.beta_start_ns), pan.theta, pan.lambda1, pan.dt_ns)
        assert fast["valid"][k] and fast["converged"][k]
        assert fast["A_theta_MHz"][k] / MHZ_PER_RAD_NS == pytest.approx(slow.amplitude, rel=1e-5)
        assert fast["beta_ns"][k] == pytest.approx(slow.shape.beta_ns, abs=1e-5)
        assert fast["gate_error"][k] == pytest.approx(slow.gate_error, abs=1e-7)
        assert fast["internal_leakage"][k] == pytest.approx(slow.internal_leakage, abs=1e-7)


def test_invalid_points_are_marked_not_filled():
    pan = panel()
    out = evaluate(pan, [1.0, 0.5], [0.0, 30.0], [1.0, 1.0], [0.5, 0.5])  # A_m = 1 at f_m = 0: no area
    assert not out["valid"][0] and np.isnan(out["max_P2b"][0]) and np.isnan(out["gate_error"][0])
    assert out["valid"][1] and np.isfinite(out["max_P2b"][1])
    strict = evaluate(panel(max_gate_error=1e-9), [0.5], [30.0], [1.0], [0.5])  # calibrated, error too large
    assert not strict["valid"][0] and np.isnan(strict["max_P2b"][0]) and strict["gate_error"][0] > 1e-9


def test_drag_column_equals_the_fig2_machinery():
    pan = panel(n_Am=5, n_fm=3)
    Am, fm = grid_axes({**SETTINGS, "n_Am": 5, "n_fm": 3})
    grid = landscape(pan, Am, fm)
    zero = int(np.flatnonzero(Am == 0.0)[0])
    assert np.allclose(grid["max_P2b"][zero], drag_leakage(pan), rtol=1e-6, atol=1e-10)


def test_drag_leakage_falls_with_gate_time_at_bias_point_1():
    for theta in THETAS:
        leak = [drag_leakage(panel(tg=tg, theta=theta)) for tg in (16.0, 20.0, 24.0)]
        assert leak[0] > leak[1] > leak[2], (theta, leak)


@pytest.mark.parametrize("bias", [1, 2, 3])
def test_optimum_at_16_ns_suppresses_leakage(bias):
    Am, fm = grid_axes(SETTINGS)
    for theta in THETAS:
        pan = panel(bias=bias, theta=theta)
        grid = landscape(pan, Am, fm)
        paper = TABLE.get((bias, 16.0, "qa", "wahwah", theta))
        row = optimum_row(pan, {"bias_point": bias}, Am, fm, grid, paper, SETTINGS["optimiser_starts"],
                          SETTINGS["optimiser_max_evals"])
        assert row["max_P2b_opt"] <= 1e-2
        assert row["gate_error_opt"] <= pan.max_gate_error
        assert row["max_P2b_opt"] < 1e-2 * row["max_P2b_drag"]
        if paper:
            assert row["max_P2b_local"] <= row["max_P2b_paper_cal"] + 1e-15  # refined from Table S3's point
            assert row["max_P2b_opt"] <= row["max_P2b_paper"]
            assert row["gate_error_opt"] <= row["gate_error_paper"]


def test_landscape_grid_must_contain_the_drag_column():
    cfg = {**CONFIG, "device": DEVICE, "landscape": {**CONFIG["landscape"], "n_Am": 40}}
    with pytest.raises(ConfigError, match="A_m = 0"):
        validate_run_config(cfg, [str(ROOT / "config" / "config.yaml")])
