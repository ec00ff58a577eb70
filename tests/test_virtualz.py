"""Virtual-Z calibration (issue 4, section 5)."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from wahwah.physics.engine import GateSuperops, gate_superops
from wahwah.physics.pulses import MHZ_PER_RAD_NS
from wahwah.physics.superop import frame_phases
from wahwah.control.gateset import optimised_gates
from wahwah.experiments.virtualz import (AXES, VirtualZRun, echo_phases, phase_per_pulse,
                             with_coupling)

N_MAX = 4


@pytest.fixture(scope="module")
def sops(system, pulses):
    return {key: gate_superops(system, *p) for key, p in pulses.items()}


def spectator_echo(system, sops, spectator, driven, axis="x"):
    return echo_phases(system, spectator, sops[(spectator, "drag", "pi/2")], sops[(spectator, "drag", "pi")],
                       driven, N_MAX, 2.0, AXES[axis])


def test_sign_convention_with_a_known_z_rotation(system, sops):
    """A 'pulse' that is exactly Rz(alpha) = exp(i alpha n) on Q_b gives alpha per pulse."""
    alpha = 0.3
    m = len(system.weights["qb"])
    z = np.broadcast_to(np.diag(frame_phases(3, alpha)), (m, 9, 9))
    fake = GateSuperops("qa", 0.0, {"qb": z}, {"qb": 0.0}, {}, {})
    slope, rms = phase_per_pulse(spectator_echo(system, sops, "qb", fake))
    assert slope == pytest.approx(alpha, abs=1e-6)
    assert rms < 1e-6


@pytest.mark.parametrize("theta,paper", [("pi", 38.0), ("pi/2", 8.2)])
def test_qb_phase_linear_in_n_and_axis_independent(system, sops, theta, paper):
    driven = sops[("qa", "wahwah", theta)]
    per_axis = {ax: phase_per_pulse(spectator_echo(system, sops, "qb", driven, ax)) for ax in AXES}
    slopes = [np.rad2deg(s) for s, _ in per_axis.values()]
    assert abs(slopes[0] - slopes[1]) < 0.05  # deg per pulse
    assert max(np.rad2deg(r) for _, r in per_axis.values()) < 0.5  # linear in n
    assert abs(slopes[0]) == pytest.approx(paper, rel=0.3)


def test_qa_phase_scales_with_the_coupling_squared(system, pulses, sops):
    """Off-resonant (AC Stark) phase: proportional to lambda_1^2 of the omega_01^b drive on Q_a."""
    def phase(lam):
        s = with_coupling(system, "qb", "qa", lam)
        driven = gate_superops(s, *pulses[("qb", "drag", "pi")])
        return np.rad2deg(phase_per_pulse(spectator_echo(s, sops, "qa", driven))[0])

    assert phase(2.0) / phase(1.0) == pytest.approx(4.0, rel=0.02)




def gates_table(pulses):
    rows = []
    for (target, env, theta), (shape, amp, _) in pulses.items():
        rows.append({"bias_point": 1, "tg_ns": 16.0, "target": target, "envelope": env, "theta": theta,
                     "parameters": "paper", "Am": shape.Am, "fm_MHz": shape.fm_MHz, "beta_ns": shape.beta_ns,
                     "sigma_ns": shape.sigma, "edge_offset": False, "A_theta_MHz": amp * MHZ_PER_RAD_NS})
    return pd.DataFrame(rows)


def test_run_with_a_synthetic_optima_table(system, pulses):
    shape, amp, _ = pulses[("qa", "wahwah", "pi")]
    optima = pd.DataFrame([{"bias_point": 1, "tg_ns": 16.0, "theta": "pi", "Am_opt": shape.Am,
                            "fm_MHz_opt": shape.fm_MHz, "beta_ns_opt": shape.beta_ns,
                            "A_theta_MHz_opt": amp * MHZ_PER_RAD_NS},
                           {"bias_point": 2, "tg_ns": 16.0, "theta": "pi", "Am_opt": 0.1, "fm_MHz_opt": 50.0,
                            "beta_ns_opt": 0.1, "A_theta_MHz_opt": 30.0}])
    opt = optimised_gates(optima, 1, 16.0, 0.25, False)
    assert list(opt) == ["pi"] and opt["pi"][0] == replace(shape, sigma_ns=4.0)
    assert opt["pi"][1] == pytest.approx(amp)
    settings = {"n_max": 2, "buffer_ns": 2.0, "axes": ["x", "y"], "qb_drive_coupling_to_qa": "fitted",
                "coupling_scan": {"min": 0.5, "max": 2.5, "points": 2}, "pulse_parameters": "paper"}
    table, traces, scan, coupling = VirtualZRun(system, gates_table(pulses), {"tg_ns": 16.0, "parameters": "paper"},
                                                settings).run(opt, fitted=1.366)
    same = table.set_index(["spectator", "envelope", "theta", "parameters"])
    # identical pulse under both labels: identical phase
    assert same.loc[("qb", "wahwah", "pi", "optimised"), "phase_deg_per_pulse"] == pytest.approx(
        same.loc[("qb", "wahwah", "pi", "paper"), "phase_deg_per_pulse"], abs=1e-9)
    # the fitted coupling (the inference's value, passed in) is used for the Q_a rows: about 9.3 deg per Q_b DRAG pi
    assert abs(same.loc[("qa", "drag", "pi", "paper"), "phase_deg_per_pulse"]) == pytest.approx(9.3, rel=1e-2)
    assert coupling["used"] == coupling["fitted"] == 1.366 and coupling["derived"] == 1.0
    assert set(table.columns) >= {"spectator", "driven", "envelope", "theta", "parameters", "phase_deg_per_pulse",
                                  "paper_deg_per_pulse"}
    assert len(scan) == 2 and set(traces.axis) == {"x", "y"}
