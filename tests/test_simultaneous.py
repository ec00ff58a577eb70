"""Simultaneous gates and simultaneous RB of a pair (experiments.simultaneous, issue 15 part 3)."""

import copy

import numpy as np
import pytest

from wahwah.control.gates import calibrate
from wahwah.experiments.rb import simulate_rb
from wahwah.experiments.rb_sequences import IDENTITY, PULSE, draw_sequences, ideal_gate
from wahwah.experiments.simultaneous import family_gates, simulate_simultaneous, simultaneous_gate_rows
from wahwah.physics.device import load_device
from wahwah.physics.engine import open_system
from wahwah.physics.model import driven_transmon
from wahwah.physics.multitone import Tone, transmon_propagator, transmon_superop
from wahwah.physics.pulses import THETAS, Shape
from wahwah.physics.superop import unvec, vec

from conftest import ROOT

LEVELS, DT, TB = 3, 0.2, 2.0
PAIR = ("qa", "qb")


@pytest.fixture(scope="module")
def chip():
    return load_device(ROOT / "config" / "devices" / "four_transmon_example.yaml", 1)


@pytest.fixture(scope="module")
def drag(chip):
    """transmon -> theta -> (shape, amplitude) of calibrated 16 ns DRAG pulses."""
    out = {}
    for k in PAIR:
        op = driven_transmon(chip, k, k, LEVELS)
        out[k] = {}
        for th in THETAS:
            g = calibrate(op, Shape(16.0, beta_ns=0.5), THETAS[th], chip.lambdas(k, k, LEVELS)[0], DT)
            out[k][th] = (g.shape, g.amplitude)
    return out


@pytest.fixture(scope="module")
def system(chip):
    return open_system(chip, LEVELS, DT, 4.0, 1e-4)


def test_simultaneous_gates_without_crosstalk_are_the_gates_alone(chip, drag):
    """With every coupling of a drive to the other transmon removed, both at once = each alone."""
    rows = simultaneous_gate_rows(chip, PAIR, drag, "drag", LEVELS, DT, 4)
    assert all(r["leakage_simultaneous_max"] >= 0 for r in rows)
    quiet = copy.deepcopy(chip)
    for c, k in (("qa", "qb"), ("qb", "qa")):
        quiet.couplings[c][k] = [0.0, 0.0]
    for r in simultaneous_gate_rows(quiet, PAIR, drag, "drag", LEVELS, DT, 4):
        assert r["gate_error_simultaneous_max"] == pytest.approx(r["gate_error_alone"], abs=1e-12)
        assert r["leakage_simultaneous_max"] == pytest.approx(r["leakage_alone"], abs=1e-12)


def test_simultaneous_rb_with_idle_partner_is_standard_rb(system, drag):
    seqs = {k: draw_sequences(k, "experiment", 4, 2, 2, seed) for k, seed in zip(PAIR, (1, 2))}
    idle = seqs["qb"]
    for name in ("pauli_code", "half_code", "recovery_code"):
        getattr(idle, name)[:] = IDENTITY
    gates = family_gates(system, PAIR, drag, 15)
    points = np.arange(5)
    both = simulate_simultaneous(system, seqs, gates, TB, points)
    alone = simulate_rb(system, {"qa": seqs["qa"]}, {"qa": gates.pulses["qa"]}, TB, points)
    for k in PAIR:
        assert np.allclose(both.populations[k], alone.populations[k], atol=1e-12)


def test_simultaneous_rb_matches_direct_propagation(chip, system, drag):
    """A short simultaneous sequence against slot-by-slot direct superoperators of the pulses at their start times."""
    seqs = {k: draw_sequences(k, "experiment", 3, 1, 1, seed) for k, seed in zip(PAIR, (5, 6))}
    gates = family_gates(system, PAIR, drag, 15)
    n = 3
    result = simulate_simultaneous(system, seqs, gates, TB, np.array([n]))
    slots = []  # (theta, codes per carrier, phases per carrier) in time order, the data point at N = n
    for k in range(n + 1):
        if k > 0:
            role = ("half", "pi/2") if k < n else ("recovery", "pi/2")
            slots.append((role[1], {c: getattr(seqs[c], f"{role[0]}_code")[0, k] for c in PAIR},
                          {c: getattr(seqs[c], f"{role[0]}_phase")[0, k] for c in PAIR}))
        slots.append(("pi", {c: seqs[c].pauli_code[0, k] for c in PAIR}, {c: seqs[c].pauli_phase[0, k] for c in PAIR}))
    tg = 16.0
    for k in PAIR:
        w = system.weights[k]
        rho = np.zeros((LEVELS, LEVELS), complex)
        rho[0, 0] = 1
        v = np.tile(vec(rho), (len(w), 1))
        t = 0.0
        for theta, codes, phases in slots:
            tones = [Tone(c, *drag[c][theta], phases[c], t) for c in PAIR if codes[c] == PULSE]
            if tones:
                s = transmon_superop(chip, k, tones, LEVELS, DT, system.noise[k], system.detunings[k], (t, t + tg))
                v = np.einsum("mij,mj->mi", s, v)
            else:
                v = np.einsum("mij,mj->mi", system.idle(k, tg), v)
            v = np.einsum("mij,mj->mi", system.idle(k, TB), v)
            t += tg + TB
        pops = np.real(np.diag(unvec(w @ v)))
        assert np.allclose(result.populations[k][0, 0], pops, atol=1e-9)
    ideal = np.array([1.0, 0.0])
    for theta, codes, phases in slots:
        ideal = ideal_gate(codes["qa"], phases["qa"], THETAS[theta]) @ ideal
    assert int(abs(ideal[1]) ** 2 > 0.5) == result.ideal_level["qa"][0, 0]


def test_joint_objective_is_the_direct_propagation_and_its_gradient_exact(chip, drag):
    """The joint objective's errors are those of the pair propagated directly, and its gradient matches finite
    differences; a few iterations lower the mean simultaneous error."""
    from wahwah.control.gates import gate_errors
    from wahwah.control.joint import JointObjective, optimise_joint

    obj = JointObjective(chip, PAIR, np.pi, 16.0, 5, LEVELS, DT, 3, 0.6, alone_weight=0.7)
    x = obj.project({k: drag[k]["pi"] for k in PAIR})
    pulses, errors = obj.pulses(x), obj.errors(x)
    for i, k in enumerate(PAIR):
        other = PAIR[1 - i]
        direct = [gate_errors(transmon_propagator(chip, k, [Tone(k, pulses[k], 1.0), Tone(other, pulses[other], 1.0, p)],
                                                  LEVELS, DT), np.pi) for p in obj.psi]
        assert np.allclose(errors[k], direct, rtol=1e-9, atol=1e-13)
    _, grad = obj(x)
    step = 1e-6 * np.random.default_rng(3).standard_normal(x.size)
    assert (obj(x + step)[0] - obj(x - step)[0]) / 2 == pytest.approx(grad @ step, rel=1e-5)
    best = optimise_joint(chip, PAIR, np.pi, 16.0, {k: drag[k]["pi"] for k in PAIR},
                          {"basis": 5, "phases": 3, "max_amplitude_MHz": 100.0, "alone_weight": 1.0,
                           "max_iterations": 15}, LEVELS, DT)
    assert sum(best.mean_error.values()) < 0.5 * sum(best.start_mean_error.values())
