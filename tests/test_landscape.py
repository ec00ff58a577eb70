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


def test_landscape_step_is_converged():
    """landscape.dt_ns (the config's 0.3 ns, above numerics.dt_ns) against a four times finer step on a coarse grid:
    the same valid points, log10 max_phi P2b within 1e-3 and gate errors within 1e-6."""
    assert SETTINGS["dt_ns"] > CONFIG["numerics"]["dt_ns"]
    settings = {**SETTINGS, "n_Am": 5, "n_fm": 6}
    Am, fm = grid_axes(settings)
    coarse = landscape(panel(n_Am=5, n_fm=6), Am, fm)
    fine = landscape(panel(n_Am=5, n_fm=6, dt_ns=SETTINGS["dt_ns"] / 4), Am, fm)
    assert coarse["valid"].sum() >= 20 and np.array_equal(coarse["valid"], fine["valid"])
    ok = coarse["valid"]
    assert np.max(np.abs(np.log10(coarse["max_P2b"][ok] / fine["max_P2b"][ok]))) < 1e-3
    assert np.max(np.abs(coarse["gate_error"][ok] - fine["gate_error"][ok])) < 1e-6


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


def test_fast_propagators_match_the_magnus_chain_for_odd_steps_and_asymmetric_pulses():
    from wahwah.physics.batched import fast_propagators
    from wahwah.physics.propagate import pulse_propagators
    rng = np.random.default_rng(3)
    for tg in (16.1, 20.0):  # 81 steps (odd: a middle step) and 100
        pan = panel(tg=tg)
        env = envelopes(pan, [0.9, -0.6, 0.0], [12.5, 40.0, 0.0])
        amps = env.first_estimate[:, None, None] * 1.02
        betas = np.array([0.9, -0.3, 0.6])[:, None, None]
        for op in (pan.op_a, pan.op_b):
            ref = pulse_propagators(op, amps * env.i, amps * betas * env.q, env.h)
            fast = fast_propagators(op, amps * env.i, amps * betas * env.q, env.h)
            assert np.max(np.abs(fast - ref)) < 1e-12
            block = fast_propagators(op, amps * env.i, amps * betas * env.q, env.h, qubit_block=True)
            assert np.max(np.abs(block - ref[:, :2, :2])) < 1e-12
    # envelopes without the time symmetry take the whole chain
    omega_i, omega_q = rng.normal(0, 0.3, (2, 2, 2, 80))
    ref = pulse_propagators(pan.op_a, omega_i, omega_q, 0.2)
    assert np.max(np.abs(fast_propagators(pan.op_a, omega_i, omega_q, 0.2) - ref)) < 1e-12


def test_state_train_equals_the_propagator_train():
    from wahwah.control.landscape import train_leakage
    pan = panel(n_phases=37)
    env = envelopes(pan, [0.0, 0.9, 0.5], [0.0, 12.5, 60.0])
    u_b = propagators(pan.op_b, env, np.arange(3), env.first_estimate, [0.6, 0.9, 1.2])
    trains = train_propagators(u_b[:, None], pan.op_b, pan.phases, pan.n_pulses, pan.buffer_ns)
    p2 = np.abs(trains[..., 2, :] @ embed(INITIAL_STATES["qb"], pan.op_b.levels)) ** 2
    assert np.max(np.abs(train_leakage(pan, u_b) - p2)) < 1e-13


def test_boundary_beta_is_linear_between_the_outermost_calibrated_columns():
    from wahwah.experiments.measured_landscape import boundary_beta
    fm = np.array([0.0, 10.0, 20.0, 40.0])
    beta = np.array([[1.0, 5.0, 5.0, 2.0], [np.nan, 0.5, 9.0, 1.5], [np.nan, np.nan, np.nan, 1.0]])
    out = boundary_beta(fm, {"beta_ns": beta})
    assert np.allclose(out[0], [1.0, 1.25, 1.5, 2.0])
    assert np.allclose(out[1], [1 / 6, 0.5, 5 / 6, 1.5])  # no pulse at f_m = 0: the line through the next column
    assert np.all(np.isnan(out[2]))


@pytest.mark.parametrize("theta", ["pi", "pi/2"])
def test_measured_procedure(theta):
    """Fig. S3 (a, c)'s procedure beside the calibrated map, on a coarse grid.

    What must hold: beta is the calibrated one at the ends of the f_m range and linear in
    f_m between; at the ends the pulses are the calibrated pulses, so their maps differ by
    the phase grid alone (80 against 200 phases), and both maxima lie below the maximum over
    the union of the two grids; everywhere the procedure's gate error is no smaller than the
    calibrated one (the calibration minimises it over A_theta and beta, the procedure over
    A_theta at a given beta). The leakage itself has no such bound inside: the calibrated
    beta minimises Q_a's gate error, not Q_b's P2b, so the procedure's map may lie lower.
    """
    from wahwah.experiments.measured_landscape import measured_procedure
    settings = {**SETTINGS, "n_Am": 5, "n_fm": 6}
    pan = panel(theta=theta, n_Am=5, n_fm=6)
    Am, fm = grid_axes(settings)
    grid = landscape(pan, Am, fm)
    out = measured_procedure(pan, Am, fm, grid, 80)
    ends = [0, -1]
    cal = np.isfinite(grid["beta_ns"][:, ends])
    assert np.array_equal(out["beta_ns"][:, ends][cal], grid["beta_ns"][:, ends][cal])
    line = grid["beta_ns"][:, :1] + (grid["beta_ns"][:, -1:] - grid["beta_ns"][:, :1]) * (fm - fm[0]) / (fm[-1] - fm[0])
    rows = np.all(cal, axis=1)
    assert np.allclose(out["beta_ns"][rows], line[rows], rtol=0, atol=1e-12)
    both = out["valid"] & grid["valid"]
    assert both.sum() >= 0.8 * both.size
    assert np.all(out["gate_error"][both] >= grid["gate_error"][both] - 1e-12)
    edge = both[:, ends]
    for key, tol in (("A_theta_MHz", 1e-5), ("gate_error", 1e-9)):
        assert np.allclose(out[key][:, ends][edge], grid[key][:, ends][edge], rtol=tol, atol=1e-12)
    assert np.allclose(out["max_P2b_panel_phases"][:, ends][edge], grid["max_P2b"][:, ends][edge], rtol=1e-5,
                       atol=1e-10)
    proc, cal80 = out["max_P2b"][:, ends][edge], out["max_P2b_calibrated_procedure_phases"][:, ends][edge]
    assert np.allclose(proc, cal80, rtol=1e-5, atol=1e-10)  # the same pulses on the same phases
    union = out["max_P2b_calibrated_union_phases"][:, ends][edge]
    assert np.all(grid["max_P2b"][:, ends][edge] - proc <= union - cal80 + 1e-10)  # the phase grid's effect
    assert np.all(proc <= union * (1 + 1e-5) + 1e-10)
    assert np.all(out["max_P2b"][both] <= out["max_P2b_union_phases"][both])
    assert np.all(grid["max_P2b"][grid["valid"]] <= out["max_P2b_calibrated_union_phases"][grid["valid"]] + 1e-14)


def test_measured_procedure_settings_are_validated():
    cfg = {**CONFIG, "device": DEVICE,
           "landscape": {**CONFIG["landscape"], "measured_procedure": {"enabled": True, "n_phases": 0}}}
    with pytest.raises(ConfigError, match="n_phases"):
        validate_run_config(cfg, [str(ROOT / "config" / "config.yaml")])
    cfg["landscape"]["measured_procedure"] = {"enabled": True, "phases": 80}
    with pytest.raises(ConfigError):
        validate_run_config(cfg, [str(ROOT / "config" / "config.yaml")])
