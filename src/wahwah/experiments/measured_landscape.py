"""The experiment's procedure for the measured maps of Fig. S3 (a, c), beside the calibrated landscape.

beta calibrated at the ends of the f_m range only and linear in f_m between (:func:`boundary_beta`),
A_theta calibrated at that beta, max of P2b over the measured maps' phase count (:func:`measured_procedure`).
"""

from __future__ import annotations

import numpy as np

from wahwah.control.gates import ANGLE_TOLERANCE, rotation_angles
from wahwah.control.landscape import Envelopes, Panel, calibrate_fixed_beta, envelopes, propagators, train_leakage
from wahwah.physics.pulses import MHZ_PER_RAD_NS


def boundary_beta(fm_MHz: np.ndarray, grid: dict) -> np.ndarray:
    """beta (ns) of the measured maps: at each A_m, linear in f_m between the calibrated betas of the f_m range's ends.

    Each end is the outermost column with a calibrated beta (the f_m = 0 end has none where
    A_m = 1: no in-phase area); a row with fewer than two such columns is NaN.
    """
    fm = np.asarray(fm_MHz, float)
    beta = np.full(grid["beta_ns"].shape, np.nan)
    for i, row in enumerate(grid["beta_ns"]):
        ends = np.flatnonzero(np.isfinite(row))
        if len(ends) < 2:
            continue
        lo, hi = ends[0], ends[-1]
        beta[i] = row[lo] + (row[hi] - row[lo]) * (fm - fm[lo]) / (fm[hi] - fm[lo])
    return beta


PROCEDURE_FIELDS = ("beta_ns", "A_theta_MHz", "x", "gate_error", "rotation_angle_rad", "valid", "converged",
                    "iterations", "max_P2b", "phase_of_max_rad", "max_P2b_panel_phases",
                    "max_P2b_calibrated_procedure_phases", "max_P2b_calibrated_union_phases",
                    "max_P2b_union_phases")


def measured_procedure(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, n_phases: int,
                       log=None) -> dict[str, np.ndarray]:
    """The map by the experiment's procedure for Fig. S3 (a, c), beside the calibrated ``grid`` of :func:`landscape`.

    beta by :func:`boundary_beta` (optimised, i.e. calibrated, at the ends of the f_m range
    and linear in f_m between), A_theta calibrated at that beta (:func:`calibrate_amplitude`,
    from the grid's A / A_est), and the max of P2b over ``n_phases`` phases. Arrays
    (len(Am), len(fm_MHz)) of :data:`PROCEDURE_FIELDS`: ``max_P2b`` and its phase over the
    procedure's phases, ``max_P2b_panel_phases`` over the panel's (the procedure's beta
    alone), ``max_P2b_calibrated_procedure_phases`` the calibrated pulses over the
    procedure's phases (the phase grid alone), and both maxima over the union of the two
    phase grids (the largest of either, exactly). Invalid points (the rules of
    :func:`evaluate`) are NaN.
    """
    shape = grid["beta_ns"].shape
    out = {k: np.full(shape, np.nan) for k in PROCEDURE_FIELDS}
    out.update(valid=np.zeros(shape, bool), converged=np.zeros(shape, bool), iterations=np.zeros(shape, int))
    out["beta_ns"] = boundary_beta(fm_MHz, grid)
    A, F = np.meshgrid(np.asarray(Am, float), np.asarray(fm_MHz, float), indexing="ij")
    ok = np.flatnonzero((np.isfinite(out["beta_ns"]) & np.isfinite(grid["x"])).ravel())
    if not len(ok):
        return out
    env = envelopes(panel, A.ravel()[ok], F.ravel()[ok])
    est, beta = env.first_estimate, out["beta_ns"].ravel()[ok]
    cal = calibrate_fixed_beta(panel, env, beta, grid["x"].ravel()[ok])
    angle = rotation_angles(cal.u)
    flat = {k: v.reshape(-1) for k, v in out.items()}  # views
    for key, value in (("A_theta_MHz", cal.x * est * MHZ_PER_RAD_NS), ("x", cal.x), ("gate_error", cal.gate_error),
                       ("rotation_angle_rad", angle), ("converged", cal.converged), ("iterations", cal.iterations)):
        flat[key][ok] = value
    valid = (np.abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta) & (cal.gate_error <= panel.max_gate_error)
    good = ok[valid]
    flat["valid"][good] = True
    procedure_phases = 2 * np.pi * np.arange(n_phases) / n_phases
    phases = np.concatenate([procedure_phases, panel.phases])
    if len(good):
        sub = Envelopes(est[valid], env.i[valid], env.q[valid], env.h, env.line, env.tg_ns)
        p2 = train_leakage(panel, propagators(panel.op_b, sub, np.arange(len(good)), cal.x[valid] * est[valid],
                                              beta[valid]), phases)
        k = np.argmax(p2[:, :n_phases], axis=1)
        flat["max_P2b"][good] = p2[np.arange(len(good)), k]
        flat["phase_of_max_rad"][good] = procedure_phases[k]
        flat["max_P2b_panel_phases"][good] = p2[:, n_phases:].max(axis=1)
        flat["max_P2b_union_phases"][good] = p2.max(axis=1)
    calibrated = np.flatnonzero(grid["valid"].ravel())
    if len(calibrated):
        amplitude = grid["A_theta_MHz"].ravel()[calibrated] / MHZ_PER_RAD_NS
        sub = envelopes(panel, A.ravel()[calibrated], F.ravel()[calibrated])
        p2 = train_leakage(panel, propagators(panel.op_b, sub, np.arange(len(calibrated)), amplitude,
                                              grid["beta_ns"].ravel()[calibrated]), phases)
        flat["max_P2b_calibrated_procedure_phases"][calibrated] = p2[:, :n_phases].max(axis=1)
        flat["max_P2b_calibrated_union_phases"][calibrated] = p2.max(axis=1)
    if log:
        both = out["valid"] & grid["valid"]
        ratio = np.log10(out["max_P2b"][both] / grid["max_P2b"][both])
        log(f"measured procedure ({n_phases} phases): {out['valid'].sum()}/{out['valid'].size} valid, "
            f"log10(procedure / calibrated) median {np.median(ratio):+.3f}, range [{ratio.min():+.3f}, "
            f"{ratio.max():+.3f}], iterations {out['iterations'][out['valid']].mean():.1f}")
    return out
