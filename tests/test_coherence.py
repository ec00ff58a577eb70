"""Decoherence model and simulated Ramsey / echo against Table S2 (issue 4, sections 1, 2)."""

from dataclasses import replace

import numpy as np
import pytest

from wahwah.analysis.coherence import echo_model, fit_echo, fit_ramsey, one_over_e_time, ramsey_model, run_coherence
from wahwah.experiments.coherence import echo, ramsey
from wahwah.physics.decoherence import (Noise, NoiseModelError, ensemble, gaussian_tphi_us, nodes_needed, noise_from_table,
                                quadrature_error)
from wahwah.physics.engine import gate_superops, open_system

SETTINGS = {"points": 61, "ramsey_span": 3.0, "echo_span": 3.0, "fringes": 6}


@pytest.mark.parametrize("transmon", ["qa", "qb"])
def test_noise_parameters_reproduce_table_s2_analytically(device, transmon):
    t = device.transmons[transmon]
    n = noise_from_table(t)
    t2r, t2e = 1e3 * t.T2_ramsey_us, 1e3 * t.T2_echo_us
    assert 1 / (2 * n.T1_ns) + n.gamma_phi == pytest.approx(1 / t2e)
    assert t2r / (2 * n.T1_ns) + n.gamma_phi * t2r + 0.5 * (n.sigma * t2r) ** 2 == pytest.approx(1.0)


def test_inconsistent_table_is_rejected(device):
    t = device.transmons["qb"]
    with pytest.raises(NoiseModelError):
        noise_from_table(replace(t, T2_ramsey_us=1.5))


def test_gauss_hermite_ensemble_and_node_count():
    dw, w = ensemble(2e-3, 12)
    assert w.sum() == pytest.approx(1.0)
    assert (w * dw**2).sum() == pytest.approx(4e-6)
    n = nodes_needed(1.628e-3, 4000.0, 1e-4)
    assert quadrature_error(n, 1.628e-3 * 4000) <= 1e-4 < quadrature_error(n - 1, 1.628e-3 * 4000)


@pytest.fixture(scope="module")
def gates(system, pulses):
    return {k: {th: gate_superops(system, *pulses[(k, "drag", th)]) for th in ("pi", "pi/2")} for k in ("qa", "qb")}


@pytest.mark.parametrize("transmon", ["qa", "qb"])
def test_simulated_t2_within_ten_percent_of_table_s2(system, gates, transmon):
    _, res = run_coherence(system, transmon, gates[transmon]["pi/2"], gates[transmon]["pi"], SETTINGS)
    assert res["T2_ramsey_us"] == pytest.approx(res["T2_ramsey_table_us"], rel=0.10)
    assert res["T2_echo_us"] == pytest.approx(res["T2_echo_table_us"], rel=0.10)
    # tighter than the issue asks: the calibration is analytic, the residual is pulse duration
    assert res["T2_ramsey_us"] == pytest.approx(res["T2_ramsey_table_us"], rel=0.03)
    assert res["T2_echo_us"] == pytest.approx(res["T2_echo_table_us"], rel=0.03)


def test_qb_ramsey_is_gaussian_like(system, gates):
    """1/f character: Q_b's fitted Ramsey envelope has a Gaussian time shorter than its exponential one."""
    _, res = run_coherence(system, "qb", gates["qb"]["pi/2"], gates["qb"]["pi"], SETTINGS)
    assert res["ramsey_Tg_us"] < res["ramsey_Te_us"]
    assert res["ramsey_Tg_us"] == pytest.approx(np.sqrt(2) / system.noise["qb"].sigma * 1e-3, rel=0.05)


def test_echo_refocuses_the_quasi_static_part(device, qb_calibrated):
    """Only quasi-static noise: Ramsey decays, the echo does not (up to pulse errors, ~1e-3 with
    calibrated beta; Table S3's beta = 0.7 leaves a 1 % detuning-dependent pi-pulse error)."""
    quiet = {k: Noise(1e30, 1e30, 0.0, 1.6e-3) for k in ("qa", "qb")}
    s = open_system(device, 3, 0.2, 2.0, 1e-6, noise=quiet)
    half = gate_superops(s, *qb_calibrated["pi/2"])
    full = gate_superops(s, *qb_calibrated["pi"])
    t = np.array([0.0, 1000.0, 1500.0])
    r = ramsey(s, "qb", half, t, 0.0)
    e = echo(s, "qb", half, full, t)
    assert abs(r[-1]) < 0.1 * abs(r[0])
    assert np.allclose(np.abs(e), abs(e[0]), rtol=1e-3)
    assert abs(e[0]) > 0.998


def test_fit_recovers_known_envelope():
    t = np.linspace(0, 2000, 121)
    s = ramsey_model(t, 0.98, 1 / 1400, 1 / 870**2, 3e-3, 0.1, 0.0)
    fit = fit_ramsey(t, s, 3e-3, 640)
    assert fit["T2_ns"] == pytest.approx(one_over_e_time(1 / 1400, 1 / 870**2), rel=1e-6)


def test_echo_fit_recovers_a_compressed_exponential():
    t = np.linspace(0, 4200, 81)
    fit = fit_echo(t, echo_model(t, -0.99, 1400.0, 1.8), 1400.0)
    assert fit["T2_ns"] == pytest.approx(1400.0, rel=1e-6) and fit["n"] == pytest.approx(1.8, rel=1e-6)


def test_gaussian_tphi_of_supplement(device):
    t = device.transmons["qb"]
    tphi = gaussian_tphi_us(t)
    assert np.exp(-t.T2_ramsey_us / (2 * t.T1_us) - (t.T2_ramsey_us / tphi) ** 2) == pytest.approx(np.exp(-1))
