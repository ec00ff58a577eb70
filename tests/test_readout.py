"""Readout (issue 9): 1-2 carriers and pulses, the measurement model, beta calibration, extraction, tune-up."""

import numpy as np
import pytest

from wahwah.analysis.readout import extract_populations, extract_populations_prerotated, threshold_fidelity
from wahwah.config.configtools import ConfigError, load_yaml
from wahwah.config.devicefile import load_device_file
from wahwah.config.runconfig import validate_run_config
from wahwah.control.gates import calibrate
from wahwah.control.gates12 import block12, calibrate_12, gate12_row, row12_superops
from wahwah.control.gateset import gate_from_row
from wahwah.experiments.readout import (PREPARATIONS, TUNEUP_IDEAL, TUNEUP_PAIRS, PulseSpec, calibrate_beta,
                                        prepared_populations, prerotated_voltages, superops_of, tuneup,
                                        tuneup_sequences)
from wahwah.physics.decoherence import Noise
from wahwah.physics.device import TRANSMONS, TWO_PI
from wahwah.physics.engine import Batch, gate_superops, open_system
from wahwah.physics.model import driven_transmon
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import THETAS, Shape
from wahwah.physics.readout import (ReadoutModel, dispersive_shifts, readout_model, resonator_of,
                                    sigma_for_fidelity)

from conftest import DEVICE_FILE, DT_NS, ROOT

LEVELS = 4  # the run's default truncation: the 1-2 pulses need the 2-3 transition to be calibrated right
TG = 16.0


@pytest.fixture(scope="module")
def raw():
    return load_device_file(DEVICE_FILE)


@pytest.fixture(scope="module")
def models(device, raw):
    return {k: readout_model(device, raw, k) for k in TRANSMONS}


@pytest.fixture(scope="module")
def noiseless4(device):
    zero = {k: Noise(np.inf, np.inf, 0.0, 0.0) for k in TRANSMONS}
    return open_system(device, LEVELS, DT_NS, 4.0, 1e-4, noise=zero)


@pytest.fixture(scope="module")
def specs(device):
    """Q_b's calibrated 0-1 DRAG (A, beta) and 1-2 DRAG pulses at 16 ns, four levels: (transition, theta) -> spec."""
    out = {}
    op = driven_transmon(device, "qb", "qb", LEVELS)
    lam = device.lambdas("qb", "qb", LEVELS)[0]
    for theta, value in THETAS.items():
        g = calibrate(op, Shape(TG, beta_ns=0.5), value, lam, DT_NS)
        out[("01", theta)] = PulseSpec(g.shape, g.amplitude, "qb", g.virtual_z_rad)
        g12 = calibrate_12(device, "qb", Shape(TG, beta_ns=0.3), value, LEVELS, DT_NS)
        out[("12", theta)] = PulseSpec(g12.shape, g12.amplitude, g12.carrier, g12.virtual_z_rad)
    return out


# --- 1-2 carriers ---------------------------------------------------------------------------------------------

def test_12_carrier_sits_at_f12_and_couples_like_its_01_drive(device):
    for k in TRANSMONS:
        t = device.transmons[k]
        assert device.carrier_GHz(f"{k}12") == pytest.approx(t.f01_GHz + 1e-3 * t.anharmonicity_MHz, abs=1e-12)
        for j in TRANSMONS:
            np.testing.assert_array_equal(device.lambdas(f"{k}12", j, LEVELS), device.lambdas(k, j, LEVELS))
    assert device.carrier_GHz("qb") == device.transmons["qb"].f01_GHz  # the 0-1 carriers are unchanged


def test_in_the_qb12_frame_the_qb_1_2_transition_is_resonant(device, noiseless4):
    e = driven_transmon(device, "qb", "qb12", LEVELS).energies
    assert e[2] - e[1] == pytest.approx(0.0, abs=1e-9)
    assert e[1] - e[0] == pytest.approx(-TWO_PI * 1e-3 * device.transmons["qb"].anharmonicity_MHz, rel=1e-9)
    # Q_a sees the qb12 tone at its f01 - f12_b: delta = -57 MHz from its 0-1 transition
    ea = driven_transmon(device, "qa", "qb12", LEVELS).energies
    assert (ea[1] - ea[0]) / TWO_PI * 1e3 == pytest.approx(-device.delta_MHz(), abs=1e-6)
    assert noiseless4.offset("qb", "qb12") == pytest.approx(TWO_PI * 1e-3 * -device.transmons["qb"].anharmonicity_MHz)
    # dynamically: a weak, long resonant pulse (area pi on lambda_2) moves |1> to |2> through the engine
    shape = Shape(200.0)
    amp = np.pi / (device.lambdas("qb12", "qb", LEVELS)[1] * shape.area())
    gate = gate_superops(noiseless4, shape, amp, "qb12")
    start = np.eye(LEVELS)[1]
    pops = Batch(noiseless4, "qb", start, 1).pulse(gate, np.zeros(1)).populations()[0]
    assert pops[2] > 0.999
    detuned = gate_superops(noiseless4, shape, amp, "qb")  # the same pulse on the 0-1 carrier: off resonance
    assert Batch(noiseless4, "qb", start, 1).pulse(detuned, np.zeros(1)).populations()[0][2] < 0.01


# --- 1-2 pulses -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("transmon", TRANSMONS)
def test_calibrated_rx12_pi_takes_1_to_2(device, transmon):
    g = calibrate_12(device, transmon, Shape(TG, beta_ns=0.3), np.pi, LEVELS, DT_NS)
    assert g.gate_error < 1e-3
    assert g.rotation_angle == pytest.approx(np.pi, abs=1e-2)
    u = pulse_propagator(driven_transmon(device, transmon, g.carrier, LEVELS), g.shape, g.amplitude, DT_NS)
    assert abs(u[2, 1]) ** 2 > 1 - 1e-3
    assert abs(u[0, 0]) ** 2 > 1 - 1e-3  # |0> stays
    assert abs(g.phase_0_rad) < 0.3  # the Stark shift of |0> (not the frame's 346 MHz x 16 ns)


def test_rx12_half_pi_and_its_row_round_trip(device, noiseless4):
    g = calibrate_12(device, "qb", Shape(TG, beta_ns=0.3), np.pi / 2, LEVELS, DT_NS)
    assert g.gate_error < 1e-3
    row = gate12_row(g, 1, TG, "pi/2")
    shape, amp = gate_from_row(row)
    assert amp == pytest.approx(g.amplitude) and shape.beta_ns == g.shape.beta_ns
    sop = row12_superops(noiseless4, row)
    assert sop.carrier == "qb12"
    pops = Batch(noiseless4, "qb", np.eye(LEVELS)[1], 1).pulse(sop, np.zeros(1)).populations()[0]
    np.testing.assert_allclose(pops[1:3], [0.5, 0.5], atol=1e-3)
    # the criterion is gates.py's shifted by one level
    u = pulse_propagator(driven_transmon(device, "qb", "qb12", LEVELS), g.shape, g.amplitude, DT_NS)
    assert block12(u).shape == (LEVELS - 1, LEVELS - 1)


# --- measurement model ------------------------------------------------------------------------------------------

def test_dispersive_pulls_reproduce_the_quoted_chi(device, raw):
    for k in TRANSMONS:
        res = resonator_of(raw, k, 1)
        d = dispersive_shifts(device.transmons[k], res)
        assert d.pulls_MHz[0] == 0.0
        assert d.pulls_MHz[1] == pytest.approx(2 * res.chi_MHz, rel=1e-9)
        # |2> pulls the resonator further than |1> (both transitions below the resonator)
        assert d.pulls_MHz[2] < d.pulls_MHz[1] < 0
        assert 30 < d.g_MHz < 100


def test_missing_readout_keys_are_named(raw):
    with pytest.raises(ValueError, match="kappa_MHz"):
        resonator_of(raw, "qb", 2)  # Table S1 gives only f_r at bias points 2 and 3


def test_tone_on_the_1_resonance_and_beta_shape(models):
    for m in models.values():
        assert m.beta.shape == (2, 3)
        np.testing.assert_allclose(m.beta[:, 1], 0.0, atol=1e-9)  # over-coupled hanger: S21 = 0 on resonance
        assert np.all(np.hypot(*m.beta) <= 1.0 + 1e-12)


def test_beta_recovered_exactly_without_shot_noise(models):
    for m in models.values():
        np.testing.assert_allclose(calibrate_beta(m, np.eye(3)), m.beta, atol=1e-9, rtol=0)


def test_fidelity_sigma_round_trip(models, device, raw):
    rng = np.random.default_rng(9)
    for k, m in models.items():
        f = resonator_of(raw, k, 1).single_shot_fidelity
        assert m.fidelity == pytest.approx(f, abs=1e-12)
        n = 100_000
        fid, _ = threshold_fidelity(m.single_shots(0, n, rng), m.single_shots(1, n, rng))
        assert fid == pytest.approx(f, abs=4 / np.sqrt(n))  # binomial error of F ~ 1/sqrt(n)
    with pytest.raises(ValueError):
        sigma_for_fidelity(models["qa"].beta, 0.0)
    assert sigma_for_fidelity(models["qa"].beta, 1.0) == 0.0


def _rms_errors(model, pops, shots, repeats, rng):
    v3 = model.sample(np.broadcast_to(pops, (repeats, 3)), shots, rng)
    v7 = prerotated_voltages(model, np.broadcast_to(pops, (repeats, 3)), shots, rng)
    e3 = extract_populations(v3, model.beta) - pops
    e7 = extract_populations_prerotated(v7, model.beta) - pops
    return np.sqrt(np.mean(e3**2)), np.sqrt(np.mean(e7**2))


def test_population_error_shrinks_as_inverse_sqrt_shots_and_7_equations_help(models):
    rng = np.random.default_rng(2014)
    m = models["qb"]
    pops = np.array([0.55, 0.3, 0.15])
    # noiseless: both inversions are exact
    np.testing.assert_allclose(extract_populations(m.mean(pops), m.beta), pops, atol=1e-12)
    np.testing.assert_allclose(extract_populations_prerotated(prerotated_voltages(m, pops), m.beta), pops, atol=1e-12)
    shots = np.array([100, 400, 1600, 6400])
    errs = np.array([_rms_errors(m, pops, s, 2000, rng) for s in shots])
    slope3 = np.polyfit(np.log(shots), np.log(errs[:, 0]), 1)[0]
    slope7 = np.polyfit(np.log(shots), np.log(errs[:, 1]), 1)[0]
    assert slope3 == pytest.approx(-0.5, abs=0.05)
    assert slope7 == pytest.approx(-0.5, abs=0.05)
    assert np.all(errs[:, 1] <= errs[:, 0])  # at equal shots per setting (3x the measurements)


def test_calibrated_beta_carries_the_preparation_errors(device, models, specs):
    system = open_system(device, LEVELS, DT_NS, 1.0, 1e-4)  # Table S2 noise, quasi-static
    prepared = prepared_populations(system, superops_of(system, "qb", specs), 2.0)
    assert prepared[0, 0] == pytest.approx(1.0)
    assert 0.99 < prepared[1, 1] < 0.9995 and 0.98 < prepared[2, 2] < prepared[1, 1]
    assert prepared[1, 0] > 1e-3  # T1 during the pi pulse
    m = models["qb"]
    beta_cal = calibrate_beta(m, prepared)
    np.testing.assert_allclose(beta_cal, m.mean(prepared).T)
    assert np.max(np.abs(beta_cal - m.beta)) > 1e-3
    # shot-noise calibration scatters around it by ~sigma / sqrt(shots)
    sampled = calibrate_beta(m, prepared, 10_000, np.random.default_rng(1))
    assert np.max(np.abs(sampled - beta_cal)) < 5 * m.sigma / 100
    assert [len(v) for v in PREPARATIONS.values()] == [0, 1, 2]


# --- tune-up ----------------------------------------------------------------------------------------------------

def test_tuneup_sequences_are_the_21_pairs():
    assert len(TUNEUP_PAIRS) == len(set(TUNEUP_PAIRS)) == 21
    assert list(np.unique(TUNEUP_IDEAL, return_counts=True)[1]) == [5, 12, 4]
    assert all(len(s) == 2 for s in tuneup_sequences("01"))
    assert all(s[0] == ("01", "pi", "x") and len(s) == 3 for s in tuneup_sequences("12"))


@pytest.fixture(scope="module")
def tuneups(noiseless4, specs, models):
    rng = np.random.default_rng(5)
    return {tr: tuneup(noiseless4, "qb", specs, tr, models["qb"], 10_000, rng, 0.2, 2.0) for tr in ("01", "12")}


@pytest.mark.parametrize("transition,tol", [("01", 5e-3), ("12", 3e-2)])
def test_tuneup_is_a_three_level_staircase_for_calibrated_pulses(tuneups, transition, tol):
    d = tuneups[transition]
    upper = "P1" if transition == "01" else "P2"
    cal = d[(d.variant == "calibrated") & (d.quadrature == "I")].sort_values("index")
    np.testing.assert_allclose(cal[upper], TUNEUP_IDEAL, atol=tol)
    # and in voltages: the mean voltages sit on the ideal staircase (three distinct levels)
    both = d[d.variant == "calibrated"]
    assert np.max(np.abs(both.V_mean - both.V_ideal)) < tol
    assert len(np.unique(np.round(both[both.quadrature == "I"].V_ideal, 6))) == 3


@pytest.mark.parametrize("transition", ["01", "12"])
def test_mis_set_pulses_leave_their_footprint(tuneups, transition):
    d = tuneups[transition][lambda x: x.quadrature == "I"]
    upper = "P1" if transition == "01" else "P2"
    p = d.pivot(index="index", columns="variant", values=upper)
    for variant in ("A_high", "A_low"):
        assert np.max(np.abs(p[variant] - p.calibrated)) > 0.2  # 20 % over/under rotation
    dev = {v: (p[v] - p.calibrated).to_numpy() for v in ("beta_high", "beta_low")}
    assert max(np.max(np.abs(x)) for x in dev.values()) > (8e-3 if transition == "01" else 4e-3)
    # DRAG errors act on the equator pairs with opposite signs for beta too high and too low
    eq = TUNEUP_IDEAL == 0.5
    assert np.corrcoef(dev["beta_high"][eq], dev["beta_low"][eq])[0, 1] < -0.8


# --- configuration ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("bad,match", [({"shots": 0}, "readout.shots"), ({"shots": 2.5}, "readout.shots"),
                                       ({"tuneup_fraction": 1.0}, "tuneup_fraction"),
                                       ({"tuneup_fraction": 0.0}, "tuneup_fraction")])
def test_readout_config_is_validated(bad, match):
    cfg = load_yaml(ROOT / "config" / "config.yaml")
    cfg["readout"] = {**cfg["readout"], **bad}
    with pytest.raises(ConfigError, match=match):
        validate_run_config(cfg, ["config/config.yaml"])


def test_readout_config_defaults():
    cfg = load_yaml(ROOT / "config" / "config.yaml")
    del cfg["readout"]
    run, _ = validate_run_config(cfg, ["config/config.yaml"])
    assert run["readout"]["shots"] >= 1 and 0 < run["readout"]["tuneup_fraction"] < 1


def test_readout_model_checks_its_shape():
    with pytest.raises(ValueError):
        ReadoutModel(np.zeros((2, 4)), 0.1)
    m = ReadoutModel(np.array([[1.0, 0.0, 0.5], [0.0, 0.0, 0.5]]), 0.0)
    np.testing.assert_allclose(m.sample(np.array([0.0, 1.0, 0.0, 0.0]), 10, np.random.default_rng(0)), [0.0, 0.0])
