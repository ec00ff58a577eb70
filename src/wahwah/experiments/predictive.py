"""RB and QPT of one model member (a device mapping), reduced, for the posterior-predictive check.

What the RB and QPT stages do, for one device, with the pulses the held-out numbers use
(Q_a and Q_b DRAG with A_theta and beta calibrated, Q_a Wah-Wah of Table S3 with A_theta
calibrated), at one gate time, on fewer sequences and step times:

* the gate set: calibrated gates, each gate's own virtual Z, and the phase each induces
  on the other transmon from the closed-system propagator (``observables.induced_phase_rad``; the
  RB stage uses the echo, which agrees to a fraction of a degree where nothing leaks);
* RB: standard Q_a DRAG and Q_b DRAG over the first ``tb_points`` buffers (the EPS(t_s)
  extrapolation), alternating Q_a DRAG / Table S3 Wah-Wah with Q_b DRAG at t_b = t_g + 4 ns;
  mean fidelities per data point;
* QPT: the exact process of Q_b (no readout, no pre-rotations) under true idling, Q_a DRAG RB
  and Q_a Wah-Wah RB at ``t_idle_ns``.

Every member uses the same sequences (common random numbers): differences between
members are the model's, not the draw's.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.control.gates import pulse_virtual_z
from wahwah.control.gateset import GateSpec, calibrate_spec
from wahwah.experiments.observables import induced_phase_rad
from wahwah.experiments.qpt import qa_train, simulate_qpt
from wahwah.experiments.rb import Case, compensation, pulse_pairs, run_case
from wahwah.experiments.rb_sequences import Sequences, draw_sequences, n_max_for, seed_for
from wahwah.physics.device import Device
from wahwah.physics.engine import OpenSystem
from wahwah.physics.model import driven_transmon
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS

OTHER = {"qa": "qb", "qb": "qa"}
# (carrier, envelope, parameters) of the pulses the held-out numbers use
PULSES = (("qa", "drag", "calibrated"), ("qb", "drag", "calibrated"), ("qa", "wahwah", "paper"))
QA_DRAG, QB_DRAG, QA_WAHWAH = PULSES


def gate_set(device: Device, cfg: dict, tg_ns: float) -> pd.DataFrame:
    """The RB gate-set table (columns of ``results/rb/gates/tg<t>.csv``) of :data:`PULSES` at ``tg_ns``.

    ``cfg``: the run's ``pulses``, ``numerics`` and ``calibration`` sections.
    """
    table = {(r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]): r
             for r in cfg["pulses"]["table"]}
    levels, dt = cfg["numerics"]["levels"], cfg["numerics"]["dt_ns"]
    rows = []
    for carrier, envelope, params in PULSES:
        for theta in THETAS:
            r = table.get((device.bias_point, float(tg_ns), carrier, envelope, theta), {})
            beta = r.get("beta_ns", 0.5 if carrier == "qa" else 0.7)
            spec = GateSpec(device.bias_point, float(tg_ns), carrier, envelope, theta, params, r.get("Am", 0.0),
                            r.get("fm_MHz", 0.0), beta, beta)
            gate = calibrate_spec(device, spec, cfg["pulses"], cfg["numerics"], cfg["calibration"]["xtol"])
            own = pulse_virtual_z(driven_transmon(device, carrier, carrier, levels), gate.shape, gate.amplitude,
                                  THETAS[theta], dt)
            spectator = driven_transmon(device, OTHER[carrier], carrier, levels)
            alpha = induced_phase_rad(spectator, pulse_propagator(spectator, gate.shape, gate.amplitude, dt), tg_ns)
            rows.append({"tg_ns": float(tg_ns), "carrier": carrier, "envelope": envelope, "parameters": params,
                         "theta": theta, "spectator": OTHER[carrier], "spectator_phase_rad": alpha,
                         "spectator_phase_deg": np.rad2deg(alpha), "own_phase_rad": own, "Am": gate.shape.Am,
                         "fm_MHz": gate.shape.fm_MHz, "beta_ns": gate.shape.beta_ns, "sigma_ns": gate.shape.sigma,
                         "edge_offset": gate.shape.edge_offset, "A_theta_MHz": gate.amplitude * MHZ_PER_RAD_NS,
                         "gate_error": gate.gate_error})
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class Reduced:
    """The reduced experiments: RB buffers and sequences, QPT idles and sequences (ns)."""

    tg_ns: float
    standard_tb_ns: tuple
    alternating_tb_ns: float
    span_ns: float
    data_points: int
    rb_sequences: dict  # transmon -> Sequences
    qpt_sequences: Sequences
    qpt_tb_ns: float
    t_idle_ns: tuple


def reduced_settings(cfg: dict, sequences: dict, full: bool) -> Reduced:
    """The member's experiments from the run config (``inference``, ``rb``, ``qpt``): the stages' own counts
    if ``full`` (standard RB over the buffers of the EPS(t_s) extrapolation), else ``inference.predictive``'s
    (the first buffers, an even spread of the sequences)."""
    pred, rb, qpt = cfg["inference"]["predictive"], cfg["rb"], cfg["qpt"]
    tg = float(pred["tg_ns"])
    std = rb["standard"]
    count = min(std["points"], rb["extrapolation_points"]) if full else pred["standard_tb_points"]  # the intercept's
    tbs = std["tb_min_ns"] + std["tb_step_ns"] * np.arange(count)
    alt = rb["alternating"]["tb_min_ns"]
    t_idle = 1e3 * np.asarray(qpt["t_idle_us"] if full else pred["qpt_t_idle_us"], float)
    n_max = n_max_for(t_idle.max() + tg + qpt["tb_ns"], tg, qpt["tb_ns"]) + 1
    qpt_seqs = draw_sequences("qa", "experiment", n_max, qpt["trains"], qpt["randomisations"],
                              seed_for(qpt["seed"], "qa", "experiment"))
    if not full:
        sequences = {k: s.subset(pred["rb_sequences"]) for k, s in sequences.items()}
        qpt_seqs = qpt_seqs.subset(pred["qpt_sequences"])
    return Reduced(tg, tuple(float(t) for t in tbs), float(alt if alt is not None else tg + 4.0),
                   1e3 * rb["span_us"], rb["data_points"], sequences, qpt_seqs, float(qpt["tb_ns"]), tuple(t_idle))


RB_CASES = {
    "qb_standard": Case("standard", (QB_DRAG,)),
    "qa_standard": Case("standard", (QA_DRAG,)),
    "alt_drag": Case("alternating", (QA_DRAG, QB_DRAG)),
    "alt_wahwah": Case("alternating", (QA_WAHWAH, QB_DRAG)),
}


def simulate_member(system: OpenSystem, table: pd.DataFrame, reduced: Reduced) -> dict:
    """Decays (tidy rows of ``run_case``) and the QPT exact outputs of one member (``table``: :func:`gate_set`).

    Each pulse's superoperators are computed once (a cache for the member's lifetime: RB and QPT share them).
    """
    with tempfile.TemporaryDirectory() as cache:
        return _simulate_member(system, table, reduced, cache)


def _simulate_member(system: OpenSystem, table: pd.DataFrame, reduced: Reduced, cache: str) -> dict:
    pairs = pulse_pairs(system, table, cache)
    rows = []
    for name, case in RB_CASES.items():
        tbs = reduced.standard_tb_ns if case.mode == "standard" else (reduced.alternating_tb_ns,)
        for tb in tbs:
            r, _ = run_case(system, case, pairs, reduced.rb_sequences, reduced.tg_ns, float(tb), reduced.span_ns,
                            reduced.data_points, compensation(table, case, True))
            rows += [{**x, "case": name} for x in r]
    t_idle = np.asarray(reduced.t_idle_ns, float)
    qpt = {"true_idle": simulate_qpt(system, None, t_idle, prep_ns=reduced.tg_ns)["channel_out"]}
    for name, (carrier, env, params) in (("drag_rb", QA_DRAG), ("wahwah_rb", QA_WAHWAH)):
        rows_a = table[(table.carrier == carrier) & (table.envelope == env) & (table.parameters == params)]
        train = qa_train(system, rows_a, reduced.qpt_sequences, reduced.qpt_tb_ns, cache_dir=cache)
        qpt[name] = simulate_qpt(system, None, t_idle, train, prep_ns=reduced.tg_ns)["channel_out"]
    return {"decays": pd.DataFrame(rows), "qpt": qpt, "t_idle_ns": t_idle}
