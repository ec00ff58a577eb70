"""Issue 20 §2: RB on the coupled pair (bus exchange J): the pair engine against the product engine, the
idle's exchange physics, the Magnus step, and the phase/start-time shortcut against direct integration."""

import numpy as np
import pandas as pd
import pytest
from scipy.linalg import expm

from wahwah.analysis.pair_rb import join_pair_columns, leakage_per_step, pair_rb_rows
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.pair_rb import simulate_pair_rb
from wahwah.experiments.rb import PulsePair, simulate_rb
from wahwah.experiments.rb_sequences import draw_sequences
from wahwah.physics.decoherence import Noise, noise_from_table
from wahwah.physics.device import TRANSMONS, TWO_PI, resolve
from wahwah.physics.engine import gate_superops, open_system
from wahwah.physics.pair_engine import PairBatch, PairSystem, markovian, pair_system, with_pair_phase
from wahwah.physics.propagate import _A1, _A2, _NODES
from wahwah.physics.pulses import Shape
from wahwah.physics.superop import liouvillian, shape_drive

from conftest import DT_NS, OPEN_LEVELS

DEVICE = "config/devices/vesterinen2014.yaml"
D = OPEN_LEVELS
COMP = {("qa", "qa", "pi"): 0.11, ("qa", "qa", "pi/2"): -0.07, ("qb", "qb", "pi"): 0.05, ("qb", "qb", "pi/2"): 0.03,
        ("qb", "qa", "pi"): 0.21, ("qb", "qa", "pi/2"): 0.04, ("qa", "qb", "pi"): -0.16, ("qa", "qb", "pi/2"): -0.02}


def device(j_MHz=0.0, **qb):
    overrides = {"extensions": {"bus_coupling_MHz": j_MHz}} if j_MHz else {}
    if qb:
        overrides["bias_points"] = {1: {"qb": qb}}
    return resolve(load_device_file(DEVICE, overrides), 1)


def table_noise(dev):
    return {k: markovian(noise_from_table(dev.transmons[k])) for k in TRANSMONS}


def index(la: int, lb: int) -> int:
    return la * D + lb


def pure(la: int, lb: int) -> np.ndarray:
    rho = np.zeros((D * D, D * D), complex)
    rho[index(la, lb), index(la, lb)] = 1.0
    return rho.T.reshape(-1)


def rho_of(v: np.ndarray) -> np.ndarray:
    return v.reshape(D * D, D * D).T


@pytest.fixture(scope="module")
def product_and_pair(device, pulses):
    """Product engine at Markovian Table S2 noise (J = 0) and its pair engine; the calibrated Table S3 DRAG
    pulses of both carriers as PulsePairs of each."""
    product = open_system(device, D, DT_NS, 1.0, 1.0, noise=table_noise(device))
    pair = pair_system(product)
    prod_pulses, pair_pulses = {}, {}
    for c in ("qa", "qb"):
        g = {th: pulses[(c, "drag", th)] for th in ("pi", "pi/2")}
        prod_pulses[c] = PulsePair(*(gate_superops(product, s, a, c) for s, a, _ in (g["pi"], g["pi/2"])))
        pair_pulses[c] = PulsePair(*(pair.gate(s, a, c) for s, a, _ in (g["pi"], g["pi/2"])))
    return product, pair, prod_pulses, pair_pulses


@pytest.mark.parametrize("mode", ["standard", "alternating"])
def test_pair_rb_at_zero_coupling_is_the_product_engine(product_and_pair, mode):
    """J = 0: the pair engine's RB (same sequences, gates, virtual Zs, Markovian noise) is the product engine's."""
    product, pair, prod_pulses, pair_pulses = product_and_pair
    seqs = {k: draw_sequences(k, "experiment", 6, 2, 2, seed) for seed, k in enumerate(TRANSMONS, 3)}
    if mode == "standard":
        seqs, tb, order = {"qb": seqs["qb"]}, 2.0, ("qb",)
    else:
        tb, order = 20.0, ("qa", "qb")
    points = np.arange(7)
    a = simulate_rb(product, seqs, prod_pulses, tb, points, COMP, order=order)
    b = simulate_pair_rb(pair, seqs, pair_pulses, tb, points, COMP, order=order)
    for k in TRANSMONS:
        np.testing.assert_allclose(b.populations[k], a.populations[k], atol=1e-8, rtol=0)
    for k in order:
        np.testing.assert_allclose(b.fidelity(k), a.fidelity(k), atol=1e-8, rtol=0)
        assert (a.fidelity(k)[:, 1:] < 1 - 1e-4).any()  # the sequences decay: the comparison has teeth
    assert (a.populations["qb"][..., 2] > 1e-6).any()  # and Q_b leaks in it


def test_idle_swaps_at_resonance_and_dresses_off_it():
    """No drive: with Q_b's f12 on Q_a's f01 the idle swaps |1a1b> -> |0a2b> after pi / (2 sqrt2 J); at the
    paper's delta the exchange only dresses (|0a2b> stays ~ 4 * 2 J^2 / delta^2); noise conserves the trace."""
    j = 4.0
    closed = {k: Noise(np.inf, np.inf, 0.0, 0.0) for k in TRANSMONS}
    res = device(j, anharmonicity_MHz=1e3 * (6.347 - 6.750))
    assert abs(res.delta_MHz()) < 1e-9
    sys = PairSystem(res, D, DT_NS, closed)
    t_swap = np.pi / (2 * np.sqrt(2) * TWO_PI * 1e-3 * j)
    out = rho_of(sys.idle(t_swap) @ pure(1, 1))
    assert np.real(out[index(0, 2), index(0, 2)]) > 0.99
    half = rho_of(sys.idle(t_swap / 2) @ pure(1, 1))
    assert np.isclose(np.real(half[index(0, 2), index(0, 2)]), 0.5, atol=0.01)
    off = device(j)
    sys = PairSystem(off, D, DT_NS, closed)
    ts = np.linspace(0, 100, 201)
    p02 = [np.real(rho_of(sys.idle(t) @ pure(1, 1))[index(0, 2), index(0, 2)]) for t in ts]
    bound = 4 * 2 * j**2 / off.delta_MHz() ** 2  # Rabi amplitude 4 (sqrt2 J)^2 / (delta^2 + 8 J^2)
    assert 0.5 * bound < max(p02) < 1.05 * bound
    # the readout's basis is the dressed one: the eigenstate of |1a1b> reads (1, 1) and shows no leakage,
    # though it holds ~ 2 J^2 / delta^2 of the bare |0a2b>
    w, v = np.linalg.eigh(sys.h0_ref())
    k = np.argmax(np.abs(v[index(1, 1)]))
    assert np.abs(v[index(0, 2), k]) ** 2 > 0.5 * 2 * j**2 / off.delta_MHz() ** 2
    b = PairBatch(sys, 1)
    b.v[:] = np.outer(v[:, k], v[:, k].conj()).T.reshape(-1)
    pops = b.idle(37.0).populations()
    assert pops["qb"][0, 2] < 1e-12 and pops["qa"][0, 1] == pytest.approx(1.0, abs=1e-12)
    # at J = 0 nothing moves
    sys0 = PairSystem(device(), D, DT_NS, closed)
    assert np.real(rho_of(sys0.idle(50.0) @ pure(1, 1))[index(1, 1), index(1, 1)]) == pytest.approx(1.0, abs=1e-12)
    # with noise: trace conserved through idles and pulses, populations relax
    noisy = PairSystem(off, D, DT_NS, table_noise(off))
    b = PairBatch(noisy, 2)
    b.v[:] = pure(1, 1)
    b.pulse(noisy.gate(Shape(16.0, beta_ns=0.5), 0.2, "qa"), np.array([0.0, 1.0])).idle(500.0)
    rho = b.v.reshape(2, D * D, D * D)
    np.testing.assert_allclose(np.einsum("nii->n", rho), 1.0, atol=1e-12)
    assert b.populations()["qb"][:, 1].max() < 0.95


def test_pulse_superoperator_converges_in_the_magnus_step():
    """Fourth order: halving the step cuts the error ~16x; the production step (0.2 ns) within 1e-6."""
    dev = device(3.0)
    shape = Shape(16.0, 0.9, 12.5, 0.9)
    ref = PairSystem(dev, D, 0.025, table_noise(dev)).gate(shape, 0.35, "qa").superop
    errs = [np.abs(PairSystem(dev, D, dt, table_noise(dev)).gate(shape, 0.35, "qa").superop - ref).max()
            for dt in (0.4, 0.2)]
    assert errs[1] < 1e-6
    assert 8 < errs[0] / errs[1] < 32


def _direct(sys: PairSystem, shape: Shape, amplitude: float, carrier: str, phase: float, t0: float,
            step: float = 0.01) -> np.ndarray:
    """Direct integration from t0 to t0 + t_g in the common frame, the carrier's phase explicit in the drive."""
    _, hx, hy = sys.operators(carrier)
    l0, lx, ly = sys.liouvillian(sys.h0_ref()), liouvillian(hx), liouvillian(hy)
    drive = shape_drive(shape, amplitude, phase, sys.offset(carrier), t0)
    n = int(round(shape.tg_ns / step))
    s = np.eye(l0.shape[0], dtype=complex)
    for k in range(n):
        gens = []
        for node in _NODES:
            oi, oq = drive(t0 + (k + node) * step)
            gens.append(l0 + oi * lx + oq * ly)
        s = expm(step * (_A1 * gens[0] + _A2 * gens[1])) @ expm(step * (_A2 * gens[0] + _A1 * gens[1])) @ s
    return s


def test_phase_and_start_time_shortcut_is_direct_integration():
    """A Q_b-carrier pulse started at t0 != 0 with phase phi, J != 0, noise on: P(phi + (w_ref - w_c) t0) S P^dag
    equals integrating the time-dependent drive in the common frame (and differs from the unrotated S)."""
    dev = device(3.0)
    sys = PairSystem(dev, D, 0.05, table_noise(dev))
    shape, amp, phase, t0 = Shape(8.0, beta_ns=0.4), 0.3, 0.7, 7.3
    gate = sys.gate(shape, amp, "qb")
    assert abs(gate.offset) > 1.0  # Q_b's carrier is 403 MHz off the common frame: the shortcut has work to do
    direct = _direct(sys, shape, amp, "qb", phase, t0)
    short = with_pair_phase(gate.superop, D, phase + gate.offset * t0)
    assert np.abs(short - direct).max() < 1e-6
    assert np.abs(gate.superop - direct).max() > 1e-2


def test_pair_columns_join_the_comparison_table_as_new_columns():
    """pair_<q>, pair_J0_<q> and their difference join model_comparison.csv; existing columns are untouched,
    a model without pair rows gets nan, and a clash with an existing column is refused."""
    table = pd.DataFrame({"model": ["supplement", "calibrated", "bus"], "rb_qb_alt_drag_eps": [0.12, 0.14, 0.13]})
    pair = pd.DataFrame(pair_rb_rows("bus", "pair", 2.5, {"rb_qb_alt_drag_eps": 0.11, "rb_qb_alt_drag_eps_leakage_spam": 0.2})
                        + pair_rb_rows("bus", "pair_J0", 0.0, {"rb_qb_alt_drag_eps": 0.15, "rb_qb_alt_drag_eps_leakage_spam": 0.19}))
    out = join_pair_columns(table, pair)
    pd.testing.assert_frame_equal(out[table.columns], table)
    bus = out.set_index("model").loc["bus"]
    assert bus.pair_rb_qb_alt_drag_eps == 0.11 and bus.pair_J0_rb_qb_alt_drag_eps == 0.15
    assert bus.pair_J_shift_rb_qb_alt_drag_eps == pytest.approx(-0.04)
    assert np.isnan(out.set_index("model").loc["supplement"].pair_rb_qb_alt_drag_eps)
    assert (pair.paper == 0.05).all()  # a per-model EPS is judged against the paper's alternating-DRAG value
    with pytest.raises(ValueError, match="already"):
        join_pair_columns(out, pair)


def test_leakage_per_step_from_the_leaked_population():
    """P2(N) = L1 / (L1 + L2) (1 - (1 - L1 - L2)^N) gives back L1; no leakage gives nan."""
    n = np.arange(0.0, 40.0, 4.0)
    for l1, l2 in ((0.04, 0.02), (0.003, 0.01)):
        p2 = l1 / (l1 + l2) * (1 - (1 - l1 - l2) ** n)
        assert leakage_per_step(n, p2) == pytest.approx(l1, rel=1e-6)
    assert np.isnan(leakage_per_step(n, 0 * n))
