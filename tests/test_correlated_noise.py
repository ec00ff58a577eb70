"""Optional correlated low-frequency noise (telegraph ensemble with jumps), issue 4 section 1."""

import numpy as np
import pytest
from scipy.linalg import expm

from wahwah.analysis.coherence import run_coherence
from wahwah.physics.decoherence import NoiseModelError, correlated_noise_from_table, noise_from_table, telegraph_ensemble
from wahwah.physics.engine import gate_superops, open_system
from wahwah.analysis.qpt import f1_f2, transfer_matrix

TAU_US = 1.0


@pytest.fixture(scope="module")
def corr(device):
    return open_system(device, 3, 0.2, 4.0, 1e-4, correlation_time_us={"qb": TAU_US}, telegraph_states=25)


def test_telegraph_ensemble_is_an_ou_like_chain():
    dw, w, gen = telegraph_ensemble(2e-3, 800.0, 21)
    assert w.sum() == pytest.approx(1.0) and np.abs(gen @ w).max() < 1e-15
    assert np.abs(gen.sum(axis=0)).max() < 1e-15 and (gen - np.diag(np.diag(gen)) >= 0).all()
    assert (w * dw**2).sum() == pytest.approx(4e-6)
    for t in (100.0, 800.0, 3000.0):
        corr = dw @ expm(gen * t) @ (w * dw)
        assert corr == pytest.approx(4e-6 * np.exp(-t / 800.0), rel=1e-10)


def test_long_correlation_time_tends_to_the_quasi_static_model(device):
    static = noise_from_table(device.transmons["qb"])
    slow = correlated_noise_from_table(device.transmons["qb"], 1e4)
    assert slow.gamma_phi == pytest.approx(static.gamma_phi, rel=2e-3)
    assert slow.sigma == pytest.approx(static.sigma, rel=2e-3)
    with pytest.raises(NoiseModelError):
        correlated_noise_from_table(device.transmons["qb"], 0.3)  # would need negative white dephasing


def test_joint_idle_equals_full_generator(corr, rng):
    v = rng.normal(size=(25, 9)) + 1j * rng.normal(size=(25, 9))
    l0, k = corr.open_transmon("qb", "qb").l0, corr.jumps["qb"]
    gen = np.kron(k, np.eye(9)).astype(complex)
    for i in range(25):
        gen[9 * i:9 * i + 9, 9 * i:9 * i + 9] += l0[i]
    ref = (expm(gen * 450.0) @ v.reshape(-1)).reshape(25, 9)
    assert np.abs(corr.idle_apply("qb", 450.0, v) - ref).max() < 1e-12
    ch = corr.idle_channel("qb", 450.0)
    eye = np.eye(3).reshape(-1)
    assert np.allclose(eye @ ch, eye)


def test_correlated_model_reproduces_table_s2_and_dephases_less_per_short_step(device, system, corr, qb_calibrated):
    half, full = (gate_superops(corr, *qb_calibrated[t]) for t in ("pi/2", "pi"))
    _, res = run_coherence(corr, "qb", half, full, {"points": 61, "ramsey_span": 3.0, "echo_span": 3.0,
                                                             "fringes": 6})
    assert res["T2_ramsey_us"] == pytest.approx(0.64, rel=0.10)
    assert res["T2_echo_us"] == pytest.approx(1.40, rel=0.10)

    def step_error(s):
        f1, f2 = f1_f2(transfer_matrix(s.idle_channel("qb", 36.0), 3))
        return 1 - (f1 + f2 + 1) / 3

    assert step_error(corr) < 0.6 * step_error(system)


def test_correlated_idling_is_close_to_the_supplement_model(corr):
    from wahwah.analysis.idling import idle_fidelities

    frame = idle_fidelities(corr, "qb", np.linspace(0, 4, 21))
    f2 = frame[frame.quantity == "F2"]
    assert np.abs(f2.simulated - f2.model).max() < 0.04  # no white part: nearly the supplement's Gaussian
