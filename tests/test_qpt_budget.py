"""QPT budget (issue 13): shortfalls to true idling per variant, on three levels with few sequences and short idles."""

import numpy as np
import pandas as pd
import pytest

from wahwah.analysis.qpt_budget import budget_table, components
from wahwah.control.gateset import gate_from_row
from wahwah.experiments.qpt_budget import (VARIANTS, budget_channels, exact_spectator_phase, phase_sensitivity_ns,
                                           variant_system)
from wahwah.experiments.rb_sequences import draw_sequences
from wahwah.experiments.virtualz import with_coupling
from wahwah.physics.engine import gate_superops, noiseless, open_system
from wahwah.physics.pulses import MHZ_PER_RAD_NS

from conftest import DT_NS, OPEN_LEVELS

T_IDLE = np.array([90.0, 270.0])
TB = 2.0


def gate_rows(system, pulses, envelope, miscalibration=1.0):
    """Q_a gates-table rows (pi, pi/2) of ``envelope`` with the induced phase 'calibrated' as
    ``miscalibration`` x its exact value (the RB stage's echo calibration stands in)."""
    rows = []
    for theta in ("pi", "pi/2"):
        shape, amp, _ = pulses[("qa", envelope, theta)]
        rows.append({"tg_ns": shape.tg_ns, "carrier": "qa", "envelope": envelope, "parameters": "test",
                     "theta": theta, "Am": shape.Am, "fm_MHz": shape.fm_MHz, "beta_ns": shape.beta_ns,
                     "sigma_ns": shape.sigma, "edge_offset": shape.edge_offset, "A_theta_MHz": amp * MHZ_PER_RAD_NS,
                     "own_phase_rad": 0.0, "spectator_phase_rad": 0.0})
    table = pd.DataFrame(rows)
    table["spectator_phase_rad"] = [miscalibration * exact_spectator_phase(system, r) for _, r in table.iterrows()]
    return table


@pytest.fixture(scope="module")
def small_system(device):
    return open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3)


@pytest.fixture(scope="module")
def drag_budget(small_system, pulses):
    """DRAG RB on Q_a, the compensation 10 % off its exact value: every variant."""
    seqs = draw_sequences("qa", "experiment", 10, 1, 4, 7)
    cases = {("true_idle", "none"): None, ("drag_rb", "test"): gate_rows(small_system, pulses, "drag", 1.1)}
    channels = budget_channels(small_system, cases, seqs, T_IDLE, 16.0, TB, t_max_us=1.0, quadrature_tol=1e-3)
    return budget_table(channels, 16.0)


def test_true_idling_has_no_shortfall_and_is_the_identity_without_noise(drag_budget):
    idle = drag_budget[drag_budget.scenario == "true_idle"]
    assert set(idle.variant) == set(VARIANTS)
    np.testing.assert_allclose(idle.shortfall, 0.0, atol=1e-12)
    clean = idle[idle.variant == "no_noise"]
    np.testing.assert_allclose(clean.F_gate, 1.0, atol=1e-9)
    np.testing.assert_allclose(clean.P_leak, 0.0, atol=1e-9)
    full = idle[idle.variant == "full"]
    assert (full.F_gate < 1 - 1e-3).all()  # the noise is on in the full model


def test_drag_loss_is_leakage_not_z_compensation(drag_budget):
    """Fig. S5: under Q_a DRAG RB the F_gate loss is Q_b leakage (F1 falls by 2 P_leak); exact instead of
    (10 % off) calibrated virtual Zs changes F_gate far less than leakage costs."""
    drag = drag_budget[drag_budget.scenario == "drag_rb"].set_index(["variant", "t_idle_us"])
    for t in T_IDLE / 1e3:
        full, exact = drag.loc[("full", t)], drag.loc[("exact_virtual_z", t)]
        assert full.leakage_shortfall > 0.05
        assert full.shortfall > 0.8 * full.leakage_shortfall
        assert full.shortfall_F1 == pytest.approx(2 * full.leakage_shortfall, rel=0.05)
        assert abs(exact.F_gate - full.F_gate) < 0.2 * full.leakage_shortfall
    parts = components(drag_budget).set_index("t_idle_us")
    assert (parts["compensation error"].abs() < 0.2 * parts["leakage (full)"]).all()


def test_exact_virtual_z_is_the_exact_phase(drag_budget, small_system, pulses):
    """The exact compensation beats the 10 % miscalibrated one (a real, if small, effect), and it is exact:
    one noiseless pulse, then the frame update, leaves the Q_b coherence |0><1| with a real coefficient."""
    drag = drag_budget[drag_budget.scenario == "drag_rb"].set_index(["variant", "t_idle_us"])
    for t in T_IDLE / 1e3:
        assert drag.loc[("exact_virtual_z", t)].F2 > drag.loc[("full", t)].F2
    clean = noiseless(small_system)
    d = clean.levels
    for _, row in gate_rows(small_system, pulses, "drag").iterrows():
        c = gate_superops(clean, *gate_from_row(row), "qa").superops["qb"][0][d, d]
        assert abs(np.angle(c * np.exp(1j * exact_spectator_phase(small_system, row)))) < 1e-12
        assert abs(np.angle(c)) > 0.1  # a phase worth compensating


def test_variant_systems_switch_off_one_part_of_the_qb_noise(small_system):
    qb = small_system.noise["qb"]
    freq = variant_system(small_system, "no_qb_frequency_noise", 1.0, 1e-3)
    assert len(freq.weights["qb"]) == 1 and freq.noise["qb"].gamma_phi == qb.gamma_phi
    white = variant_system(small_system, "no_qb_white_dephasing", 1.0, 1e-3)
    assert white.noise["qb"].gamma_phi == 0 and white.noise["qb"].sigma == qb.sigma
    relax = variant_system(small_system, "no_qb_relaxation", 1.0, 1e-3)
    assert np.isinf(relax.noise["qb"].T1_ns) and relax.noise["qb"].gamma_phi == qb.gamma_phi
    assert variant_system(small_system, "no_noise", 1.0, 1e-3).noise["qb"].sigma == 0
    assert variant_system(small_system, "full", 1.0, 1e-3) is small_system


def test_stark_phase_depends_on_qb_frequency(small_system, pulses):
    """The induced phase moves with delta (Q_b's frequency): a few ns of extra dephasing per DRAG pi pulse;
    with the Q_a drive decoupled from Q_b only free evolution (t_g) is left: zero extra."""
    row = gate_rows(small_system, pulses, "drag").iloc[0]
    assert 1.0 < phase_sensitivity_ns(small_system, row) < 6.0
    off = with_coupling(small_system, "qa", "qb", 1e-9)
    assert abs(phase_sensitivity_ns(off, row)) < 1e-6
