"""Error budget of idling Q_b under Q_a RB (issue 13): the exact process with parts of the model switched off.

Each variant changes one thing in the tomography simulation (``simulate_qpt``, exact process, no
readout) and runs true idling and every Q_a RB scenario in it, so a scenario's shortfall to true
idling is taken under the same variant:

* ``full``: the model of the QPT stage (Q_b noise, the RB stage's calibrated virtual Zs).
* ``no_noise``: no decoherence on either transmon (coherent errors: Q_b leakage and off-resonant 0-1
  driving by the Q_a pulses, residual Stark phases).
* ``exact_virtual_z``: the induced Q_b phase compensated by its exact value (the closed-system phase of
  the Q_a pulse's Q_b coherence) instead of the virtual-Z stage's echo calibration.
* ``no_qb_frequency_noise``: Q_b without its low-frequency frequency noise (sigma = 0), T1 and white
  dephasing kept.
* ``no_qb_white_dephasing``: Q_b without its white (Markovian) dephasing.
* ``no_qb_relaxation``: Q_b without relaxation (T1 and T1_21 infinite).

Q_a's own state never enters: the transmons share no coupling and Q_b sees only the drive, so a
"no Q_a internal leakage" variant is the full model by construction.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row
from wahwah.experiments.qpt import QaTrain, qa_train, simulate_qpt
from wahwah.experiments.rb_sequences import PULSE
from wahwah.physics.engine import OpenSystem, gate_superops, noiseless, open_system

VARIANTS = ("full", "no_noise", "exact_virtual_z", "no_qb_frequency_noise", "no_qb_white_dephasing",
            "no_qb_relaxation")
QB_NOISE_OFF = {"no_qb_frequency_noise": {"sigma": 0.0, "tau_c_ns": None}, "no_qb_white_dephasing": {"gamma_phi": 0.0},
                "no_qb_relaxation": {"T1_ns": np.inf, "T1_21_ns": np.inf}}


def variant_system(system: OpenSystem, variant: str, t_max_us: float, quadrature_tol: float) -> OpenSystem:
    """The open system of a variant (its Q_b noise changed, or none at all); ``t_max_us`` and
    ``quadrature_tol`` set the quasi-static nodes where the low-frequency noise becomes quasi-static."""
    if variant == "no_noise":
        return noiseless(system)
    if variant not in QB_NOISE_OFF:
        return system
    noise = {**system.noise, "qb": replace(system.noise["qb"], **QB_NOISE_OFF[variant])}
    states = [len(system.weights[k]) for k, j in system.jumps.items() if j is not None]
    return open_system(system.device, system.levels, system.dt_ns, t_max_us, quadrature_tol, noise=noise,
                       telegraph_states=states[0] if states else 25)


def exact_spectator_phase(system: OpenSystem, row, cache_dir=None) -> float:
    """The phase (rad) a Q_a pulse (gates-table row) induces on Q_b, from its closed-system superoperator.

    The Q_b coherence |0><1| picks up c (phase 0, start 0: a pulse phase or start time does not change
    it); a frame f (later pulses get phase + f) multiplies it by e^{i f}, so f = -arg(c) compensates it.
    """
    clean = noiseless(system)
    sop = gate_superops(clean, *gate_from_row(row), "qa", cache_dir).superops["qb"][0]
    d = clean.levels
    return float(-np.angle(sop[d, d]))  # column stacking: |0><1| sits at index 0 + d * 1


def qa_pulses_before(train: QaTrain, t_idle_ns: float) -> float:
    """Mean number of driven Q_a pulses (Paulis X, Y and the pi/2 pulses) that fit into an idle of t_i."""
    slot = train.pi.tg_ns + train.tb_ns
    n_fit = min(int(np.floor(t_idle_ns / slot + 1e-9)), 2 * train.sequences.n_max + 1)
    s, count = train.sequences, np.zeros(train.sequences.n_sequences)
    for j in range(n_fit):
        code = (s.half_code if j % 2 else s.pauli_code)[:, (j + 1) // 2]
        count += code == PULSE
    return float(count.mean())


def budget_channels(system: OpenSystem, scenarios: dict, sequences, t_idle_ns: np.ndarray, tg_ns: float,
                    tb_ns: float, variants=VARIANTS, t_max_us: float = 4.0, quadrature_tol: float = 1e-4,
                    cache_dir=None, log=None) -> list[dict]:
    """The exact Q_b process of every (variant, scenario): dicts with variant, scenario, parameters,
    ``channel_out`` (n_seq, n_t, 4, d, d) as ``simulate_qpt`` returns it and ``qa_pulses`` (per t_i).

    ``scenarios``: (scenario, parameters) -> Q_a gates-table rows (pi and pi/2) of the RB stage
    (``rb/gates``), or None for true idling.
    """
    out = []
    for variant in variants:
        sys_v = variant_system(system, variant, t_max_us, quadrature_tol)
        for (scenario, params), rows in scenarios.items():
            train, pulses = None, np.zeros(len(t_idle_ns))
            if rows is not None:
                train = qa_train(sys_v, rows, sequences, tb_ns, cache_dir=cache_dir)
                if variant == "exact_virtual_z":
                    train = replace(train, on_qb={r.theta: exact_spectator_phase(system, r, cache_dir)
                                                  for _, r in rows.iterrows()})
                pulses = np.array([qa_pulses_before(train, t) for t in np.sort(t_idle_ns)])
            sim = simulate_qpt(sys_v, None, t_idle_ns, train, prep_ns=tg_ns)
            out.append({"variant": variant, "scenario": scenario, "parameters": params, "t_idle_ns": sim["t_idle_ns"],
                        "channel_out": sim["channel_out"], "qa_pulses": pulses})
            if log is not None:
                log(f"{variant} {scenario} ({params}): {sim['channel_out'].shape[0]} sequences")
    return out


def phase_sensitivity_ns(system: OpenSystem, row, cache_dir=None, step_MHz: float = 0.1) -> float:
    """How much longer than t_g a Q_a pulse (gates-table row) dephases Q_b under a slow frequency shift (ns).

    A Q_b detuning dw (every level l by l dw, so delta moves with it) changes the pulse's Q_b phase by
    -(t_g + s) dw: t_g of free evolution and s from the induced (Stark) phase's dependence on delta. A
    fixed virtual Z compensates the mean phase only; s is the extra phase noise per pulse.
    """
    clean = noiseless(system)
    h = 2 * np.pi * step_MHz * 1e-3
    shifted = replace(clean, detunings={**clean.detunings, "qb": np.array([-h, h])},
                      weights={**clean.weights, "qb": np.array([0.5, 0.5])}, _idle_l0={})
    shape, amplitude = gate_from_row(row)
    sop = gate_superops(shifted, shape, amplitude, "qa", cache_dir).superops["qb"]
    d = clean.levels
    alpha = -np.angle(sop[:, d, d])
    return float(-(alpha[1] - alpha[0]) / (2 * h) - shape.tg_ns)


def spectator_phases(system: OpenSystem, rows: pd.DataFrame, cache_dir=None) -> pd.DataFrame:
    """Calibrated (RB stage) and exact induced Q_b phases of Q_a gates-table rows (rad per pulse), and the
    extra dephasing time per pulse from the phase's frequency dependence (``phase_sensitivity_ns``)."""
    return pd.DataFrame([{"envelope": r.envelope, "parameters": r.parameters, "theta": r.theta,
                          "calibrated_rad": float(r.spectator_phase_rad),
                          "exact_rad": exact_spectator_phase(system, r, cache_dir),
                          "extra_dephasing_ns": phase_sensitivity_ns(system, r, cache_dir)} for _, r in rows.iterrows()])
