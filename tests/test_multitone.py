"""Several transmons under several carriers at once, per transmon (physics.multitone, issue 15 part 1)."""

import itertools

import numpy as np
import pytest
import qutip

from wahwah.physics.decoherence import collapse_operators, noise_from_table
from wahwah.physics.device import TWO_PI, load_device
from wahwah.physics.engine import Batch, gate_superops, open_system
from wahwah.physics.model import driven_transmon, ladder_terms
from wahwah.physics.multitone import (Tone, pair_pulse, pair_superops, phase_grid, tone_quadratures,
                                      transmon_propagator, transmon_superop)
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import Shape
from wahwah.physics.superop import pulse_superop, to_own_frame, open_transmon

from conftest import ROOT

CHIP = ROOT / "config" / "devices" / "four_transmon_example.yaml"
LEVELS = 3
NAMES = ("qa", "qb", "qc")
WINDOW = (0.0, 20.0)
# Two carriers, overlapping pulses (Q_a's Wah-Wah-like from 0 ns, Q_b's DRAG-like from 4 ns); continuous edges.
TONES = [Tone("qa", Shape(16.0, 0.9, 12.5, 0.9, edge_offset=True), 0.45, 0.3, 0.0),
         Tone("qb", Shape(16.0, 0.0, 0.0, 0.7, edge_offset=True), 0.5, 1.1, 4.0)]
TIGHT = {"atol": 1e-14, "rtol": 1e-13, "max_step": 0.005, "nsteps": 10**7}


@pytest.fixture(scope="module")
def chip():
    return load_device(CHIP, 1)


@pytest.fixture(scope="module")
def short_system(chip):
    """The open system with the noise ensemble for sequences up to 1 us (Q_b: 7 members, not 4 us's 28): the
    pair's equivalences hold member by member, so the member count sets only the cost."""
    return open_system(chip, LEVELS, 0.2, 1.0, 1e-4)


def coefficient(dev, tone, frame, which):
    return lambda t: float(tone_quadratures(dev, tone, frame, np.array([t]))[which][0])


def piecewise_propagator(ham, tones, c_ops=None):
    """QuTiP propagator over WINDOW, restarted at every pulse edge (the envelopes' kinks)."""
    edges = sorted({*WINDOW} | {t.t0_ns for t in tones} | {t.end_ns for t in tones})
    out = None
    for a, b in itertools.pairwise(edges):
        u = qutip.propagator(ham, [a, b], c_ops=c_ops, options=TIGHT)[-1].full()
        out = u if out is None else u @ out
    return out


def own_frames(dev, names, frame, t):
    """Diagonal of exp(i (w_k - w_frame) n_k t), tensored over ``names`` (a joint frame change)."""
    w = np.ones(1)
    for k in names:
        w = np.kron(w, np.exp(1j * TWO_PI * (dev.carrier_GHz(k) - dev.carrier_GHz(frame)) * t * np.arange(LEVELS)))
    return w


def joint_propagator(dev):
    """The 27-dim propagator of the feedline Hamiltonian over WINDOW (carrier a's frame, then each own frame)."""
    eye = qutip.qeye(LEVELS)

    def emb(op, j):
        ops = [eye] * len(NAMES)
        ops[j] = qutip.Qobj(op)
        return qutip.tensor(*ops)

    terms = [sum(emb(np.diag(dev.frame_energies(k, "qa", LEVELS)), j) for j, k in enumerate(NAMES))]
    for tone in TONES:  # the one feedline: each carrier's field on every transmon at once
        for which in (0, 1):
            op = sum(emb(ladder_terms(dev.lambdas(tone.carrier, k, LEVELS))[which], j) for j, k in enumerate(NAMES))
            terms.append([op, coefficient(dev, tone, "qa", which)])
    joint = piecewise_propagator(qutip.QobjEvo(terms), TONES)
    return own_frames(dev, NAMES, "qa", WINDOW[1])[:, None] * joint


def test_three_transmons_match_the_joint_space(chip):
    """Tensor product of per-transmon propagators = the 27-dim feedline Hamiltonian (one common frame)."""
    joint = joint_propagator(chip)
    us = [transmon_propagator(chip, k, TONES, LEVELS, 0.005, WINDOW) for k in NAMES]
    product = np.kron(np.kron(us[0], us[1]), us[2])
    assert np.abs(product - joint).max() < 1e-9
    coarse = [transmon_propagator(chip, k, TONES, LEVELS, 0.2, WINDOW) for k in NAMES]
    assert np.abs(np.kron(np.kron(coarse[0], coarse[1]), coarse[2]) - joint).max() > 1e-8  # the check can fail


def test_one_carrier_is_the_single_carrier_path(chip):
    shape = Shape(16.0, 0.9, 12.5, 0.9)
    system = open_system(chip, LEVELS, 0.2, 4.0, 1e-4)
    for k in ("qa", "qb"):
        op = driven_transmon(chip, k, "qa", LEVELS)
        u = transmon_propagator(chip, k, [Tone("qa", shape, 0.4, 0.7)], LEVELS, 0.2, frame="qa")
        assert np.array_equal(u, pulse_propagator(op, shape, 0.4, 0.2, 0.7))
        s = transmon_superop(chip, k, [Tone("qa", shape, 0.4)], LEVELS, 0.2, system.noise[k], system.detunings[k])
        ot = open_transmon(op, system.noise[k], system.detunings[k])
        ref = to_own_frame(pulse_superop(ot, shape, 0.4, 0.2), system.offset(k, "qa"), 16.0)
        assert np.allclose(s, ref, rtol=0, atol=1e-13)
        assert np.allclose(s, gate_superops(system, shape, 0.4, "qa").superops[k], rtol=0, atol=1e-13)


def test_open_two_carriers_match_mesolve(chip):
    """One open transmon under both overlapping carriers against QuTiP's Lindblad propagator."""
    k, dw = "qb", 0.003
    noise = noise_from_table(chip.transmons[k])
    n = qutip.Qobj(np.diag(np.arange(LEVELS, dtype=float)))
    terms = [qutip.Qobj(np.diag(chip.frame_energies(k, "qa", LEVELS))) + dw * n]
    for tone in TONES:
        hx, hy = ladder_terms(chip.lambdas(tone.carrier, k, LEVELS))
        terms += [[qutip.Qobj(hx), coefficient(chip, tone, "qa", 0)], [qutip.Qobj(hy), coefficient(chip, tone, "qa", 1)]]
    ref = piecewise_propagator(qutip.QobjEvo(terms), TONES, collapse_operators(noise, LEVELS))
    w = own_frames(chip, (k,), "qa", WINDOW[1])
    ref = np.kron(w.conj(), w)[:, None] * ref  # vec(W rho W^dag) = (W* kron W) vec(rho)
    s = transmon_superop(chip, k, TONES, LEVELS, 0.01, noise, np.array([dw]), WINDOW)[0]
    assert np.abs(s - ref).max() < 1e-9


def test_relative_phase_interpolation_converges(chip, short_system, rng):
    """The pair's interpolant in the relative phase against direct computation at random phases."""
    system = short_system
    first = Tone("qa", Shape(16.0, 0.0, 0.0, 0.6), 0.2)
    second = Tone("qb", Shape(16.0, 0.0, 0.0, 0.7), 0.22)
    theta = rng.uniform(0, 2 * np.pi, (2, 3))
    errors = []
    for points in (3, 7, 11):
        pair = pair_superops(system, first, second, ("qb",), points)
        err = 0.0
        for t1, t2 in theta.T:
            direct = transmon_superop(chip, "qb", [Tone("qa", first.shape, first.amplitude, t1),
                                                   Tone("qb", second.shape, second.amplitude, t2)],
                                      LEVELS, 0.2, system.noise["qb"], system.detunings["qb"])
            err = max(err, np.abs(pair.superop("qb", t1, t2) - direct).max())
        errors.append(err)
    assert errors[2] < 1e-9 and errors[1] < errors[0] and errors[2] < errors[1]
    with pytest.raises(ValueError):
        phase_grid(4)


def test_pair_pulse_on_a_batch_starts_anywhere(chip, short_system):
    """A pair started at t0 on a Batch = direct computation of the pulses started at t0 (own frames)."""
    system = short_system
    first, second = Tone("qa", Shape(16.0, beta_ns=0.6), 0.2), Tone("qb", Shape(16.0, beta_ns=0.7), 0.22)
    pair = pair_superops(system, first, second, ("qa", "qb"), 11)
    phases = (np.array([0.3, 2.0]), np.array([1.5, -0.4]))
    for k in ("qa", "qb"):
        batch = Batch(system, k, np.array([0.6, 0.8, 0]), 2).idle(7.0)
        start = batch.v.copy()
        pair_pulse(batch, pair, *phases)
        for s in range(2):
            tones = [Tone("qa", first.shape, first.amplitude, phases[0][s], 7.0),
                     Tone("qb", second.shape, second.amplitude, phases[1][s], 7.0)]
            direct = transmon_superop(chip, k, tones, LEVELS, 0.2, system.noise[k], system.detunings[k])
            assert np.abs(batch.v[s] - np.einsum("mij,mj->mi", direct, start[s])).max() < 1e-9
