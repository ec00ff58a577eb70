"""Figs. 2 and S2: the paper's leakage claims, conservation and truncation."""

import numpy as np
import pytest

from wahwah.control.gates import calibrate
from wahwah.physics.model import driven_pair
from wahwah.physics.pulses import THETAS
from wahwah.control.landscape import INITIAL_STATES
from wahwah.experiments.strobe import population_traces, traces_frame
from wahwah.physics.propagate import embed, train_propagators

from conftest import DT_NS, LEVELS, TABLE_S3_BIAS1_TG16

PHASE = {"pi": np.deg2rad(237.0), "pi/2": np.deg2rad(319.0)}


def traces(pair, gate, theta, envelope):
    return traces_frame(pair, gate.shape, gate.amplitude, PHASE[theta], 4, 2.0, DT_NS, envelope)


def final(frame, qubit, level):
    sel = frame[(frame.qubit == qubit) & (frame.level == level)]
    return float(sel.loc[sel.t_ns.idxmax(), "population"])


@pytest.mark.parametrize("theta", ["pi", "pi/2"])
def test_drag_leaks_qb_wahwah_returns_it(pair, paper_gates, theta):
    drag = traces(pair, paper_gates[("drag", theta)], theta, "drag")
    ww = traces(pair, paper_gates[("wahwah", theta)], theta, "wahwah")
    p2b_drag, p2b_ww = final(drag, "qb", 2), final(ww, "qb", 2)
    assert p2b_drag > 0.25  # more than half of the initial P1b = 0.5 pumped into |2_b>
    assert p2b_ww < p2b_drag / 4  # Wah-Wah leaves far less
    during = ww[(ww.qubit == "qb") & (ww.level == 2)].population.max()
    assert during > 2 * p2b_ww  # |2_b> is populated only temporarily
    for frame in (drag, ww):
        assert final(frame, "qa", 2) < 0.01  # neither leaks Q_a


def test_wahwah_pi2_returns_all_population(pair, paper_gates):
    ww = traces(pair, paper_gates[("wahwah", "pi/2")], "pi/2", "wahwah")
    assert final(ww, "qb", 2) < 1e-3


def test_populations_conserved(pair, paper_gates):
    frame = traces(pair, paper_gates[("wahwah", "pi")], "pi", "wahwah")
    totals = frame.groupby(["qubit", "t_ns"]).population.sum()
    assert np.allclose(totals, 1.0, atol=1e-12)


def test_no_drive_leaves_populations(pair, paper_gates):
    gate = paper_gates[("drag", "pi")]
    t, pops = population_traces(pair["qb"], gate.shape, 0.0, 1.0, 4, 2.0, DT_NS,
                                embed(INITIAL_STATES["qb"], LEVELS))
    assert np.allclose(pops, [0.5, 0.5, 0.0, 0.0], atol=1e-13)


def test_final_state_matches_train_propagator(pair, paper_gates):
    from wahwah.physics.propagate import pulse_propagator
    gate = paper_gates[("drag", "pi")]
    psi0 = embed(INITIAL_STATES["qb"], LEVELS)
    _, pops = population_traces(pair["qb"], gate.shape, gate.amplitude, PHASE["pi"], 4, 2.0, DT_NS, psi0)
    u = pulse_propagator(pair["qb"], gate.shape, gate.amplitude, DT_NS)
    psi = train_propagators(u, pair["qb"], np.array([PHASE["pi"]]), 4, 2.0)[0] @ psi0
    assert np.abs(psi) ** 2 == pytest.approx(pops[-1], abs=1e-12)


def fig2_populations(device, envelope, levels):
    pair = driven_pair(device, "qa", levels)
    gate = calibrate(pair["qa"], TABLE_S3_BIAS1_TG16[(envelope, "pi")], THETAS["pi"], 1.0, DT_NS,
                     fix_beta=True)
    frame = traces(pair, gate, "pi", envelope)
    return frame[frame.level < 3].population.to_numpy()


@pytest.mark.parametrize("envelope", ["drag", "wahwah"])
def test_default_truncation_converged_to_1e3(device, envelope):
    """Four levels (the default): a fifth changes the Fig. 2 populations by < 1e-3."""
    diff = fig2_populations(device, envelope, 5) - fig2_populations(device, envelope, 4)
    assert np.max(np.abs(diff)) < 1e-3


def test_three_levels_are_not_converged_for_drag(device):
    """The paper's 3-level truncation misses the Stark shift of |2_b> by |3_b> (docs/modelling/device.md, "Levels beyond the listed couplings")."""
    diff = fig2_populations(device, "drag", 4) - fig2_populations(device, "drag", 3)
    assert np.max(np.abs(diff)) > 1e-2
