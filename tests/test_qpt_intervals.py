"""Bootstrap intervals of the tomography's F1, F2 and F_gate (issue 22, figS5's error bars).

Synthetic QPT: qubit -> qutrit channels given by Kraus operators, read out through beta with or
without shot noise; the intervals come from ``analysis.qpt.tomography``'s resampling of sequences.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from wahwah.analysis.qpt import bootstrap_intervals, f1_f2, tomography
from wahwah.physics.readout import ReadoutModel

from test_qpt import BETA, U, V, channels, kraus_outputs

QUANTITIES = ("F1", "F2", "F_gate")


class ExactReadout:
    """A readout without shot noise or amplifier noise: the voltages are beta times the populations."""

    beta = BETA

    def sample(self, pops, shots, rng):
        return pops @ BETA.T


def damping(gamma: float, leak: float = 0.0, phi: float = 0.0) -> list[np.ndarray]:
    """Kraus operators (3 x 2): amplitude damping gamma of |1>, leakage ``leak`` of |1> to |2>, a z rotation phi."""
    keep = np.sqrt(1 - gamma - leak)
    return [np.array([[1, 0], [0, keep * np.exp(1j * phi)], [0, 0]]), np.array([[0, np.sqrt(gamma)], [0, 0], [0, 0]]),
            np.array([[0, 0], [0, 0], [0, np.sqrt(leak)]])]


def populations(kraus) -> np.ndarray:
    """Qutrit populations (n_V, n_U, 3) of the ideal protocol on a channel."""
    out = np.zeros((len(V), len(U), 3))
    for n, u in enumerate(U):
        rho_in = (u[:, :1] @ u[:, :1].conj().T)[:2, :2]
        rho = sum(k @ rho_in @ k.conj().T for k in kraus)
        for m, v in enumerate(V):
            out[m, n] = np.real(np.diag(v @ rho @ v.conj().T))
    return out


def synthetic(per_sequence: list[list[list[np.ndarray]]]):
    """(populations (n_seq, n_t, n_V, n_U, 3), channel_out (n_seq, n_t, 4, 3, 3)) of Kraus sets per sequence and t."""
    pops = np.array([[populations(k) for k in seq] for seq in per_sequence])
    chan = np.array([[kraus_outputs(k) for k in seq] for seq in per_sequence])
    return pops, chan


def run(pops, chan, readout, shots=200, resamples=400, seed=5):
    return tomography(pops, chan, readout, BETA, shots, resamples, np.random.default_rng(seed), U, V)


def test_a_noiseless_qpt_has_zero_width_intervals():
    """Identical sequences and an exact readout: every resample is the same, so lsq and exact have no spread."""
    seq = [channels()["identity"], damping(0.2, 0.05, 0.3)]
    pops, chan = synthetic([seq] * 6)
    rows = run(pops, chan, ExactReadout())
    for r in rows:
        if r["estimator"] == "cptp":
            assert all(np.isnan(r[f"{q}_ci_{s}"]) for q in QUANTITIES for s in ("low", "high"))
            continue
        for q in QUANTITIES:
            assert r[f"{q}_ci_high"] - r[f"{q}_ci_low"] == pytest.approx(0.0, abs=1e-12)
            assert r[f"{q}_ci_low"] == pytest.approx(r[q], abs=1e-12)
    lsq = [r for r in rows if r["estimator"] == "lsq"]
    assert (lsq[1]["F1"], lsq[1]["F2"]) == pytest.approx((1 - (0.2 + 2 * 0.05) / 2, np.sqrt(0.75) * np.cos(0.3)))


def test_intervals_contain_the_estimate_and_measure_the_spread_of_sequences():
    """Sequences that damp by different amounts: the exact estimator's 95 % interval of F1 is the mean's,
    +-1.96 sigma/sqrt(n) of the per-sequence F1 (within the bootstrap's scatter); the lsq interval, with
    shot noise on top, contains its estimate and is at least as wide."""
    gammas = np.random.default_rng(11).uniform(0.0, 0.4, 40)
    pops, chan = synthetic([[damping(g, 0.02)] for g in gammas])
    rows = run(pops, chan, ReadoutModel(BETA, 0.3), shots=100, resamples=1000)
    by = {r["estimator"]: r for r in rows}
    for est in ("lsq", "exact"):
        for q in QUANTITIES:
            assert by[est][f"{q}_ci_low"] < by[est][q] < by[est][f"{q}_ci_high"], (est, q)
    f1 = 1 - (gammas + 0.04) / 2  # per sequence: F1 = 1 - (gamma + 2 leak)/2
    assert by["exact"]["F1"] == pytest.approx(f1.mean(), abs=1e-12)
    width = by["exact"]["F1_ci_high"] - by["exact"]["F1_ci_low"]
    assert width == pytest.approx(2 * 1.96 * f1.std() / np.sqrt(len(f1)), rel=0.15)
    assert by["lsq"]["F1_ci_high"] - by["lsq"]["F1_ci_low"] > 0.9 * width


def test_bootstrap_intervals_are_the_percentiles():
    rng = np.random.default_rng(2)
    boot = rng.normal(0, 0.1, (4000, 9, 4))
    out = bootstrap_intervals(boot)
    f1, f2 = f1_f2(boot)
    assert (out["F1_ci_low"], out["F1_ci_high"]) == pytest.approx(tuple(np.quantile(f1, [0.025, 0.975])))
    assert out["F_gate_ci_low"] == pytest.approx(np.quantile((f1 + f2 + 1) / 3, 0.025))
    assert out["F2_ci_high"] == pytest.approx(1.96 * 0.1 / np.sqrt(2), rel=0.1)  # (R43 + R54)/2 of N(0, 0.1^2)


def test_figS5_draws_the_intervals_with_a_legend_key():
    """plot_fidelities draws each least-squares interval as a bar of its length, and explains bars and markers."""
    from wahwah.figures.qpt import plot_fidelities
    from wahwah.figures.style import layout_problems, plt

    rows = []
    for scenario, params in (("true_idle", "none"), ("drag_rb", "calibrated")):
        for est in ("lsq", "cptp", "exact"):
            for k, t in enumerate((0.0, 500.0, 1000.0)):
                f1, f2 = 1 - 0.05 * k, 1 - 0.4 * k
                ci = {} if est == "cptp" else {f"{q}_ci_{s}": v + (0.01 * (k + 1) if s == "high" else -0.02 * (k + 1))
                                              for q, v in (("F1", f1), ("F2", f2)) for s in ("low", "high")}
                rows.append({"tg_ns": 16.0, "scenario": scenario, "parameters": params, "estimator": est,
                             "t_idle_ns": t, "F1": f1, "F2": f2, "F1_model": f1, "F2_model": f2, **ci})
    fig = plot_fidelities(pd.DataFrame(rows), ["F1", "F2"])
    assert layout_problems(fig) == []
    spans = sorted({round(float(np.ptp(seg[:, 1])), 9) for coll in fig.axes[0].collections
                    for seg in coll.get_segments()})
    assert spans == [0.03, 0.06, 0.09]  # low 0.02 (k+1) below, high 0.01 (k+1) above
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("bootstrap" in label for label in labels)
    plt.close(fig)
