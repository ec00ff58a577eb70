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

import hashlib
import tempfile
from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.control.gates import pulse_virtual_z
from wahwah.control.gateset import GateSpec, calibrate_spec
from wahwah.experiments.observables import induced_phase_rad
from wahwah.experiments.qpt import qa_train, simulate_qpt
from wahwah.experiments.rb import KEY_COLUMNS, Case, compensation, decay_rows, pulse_pairs, run_case
from wahwah.experiments.rb_sequences import Sequences, draw_sequences, n_max_for, seed_for
from wahwah.physics.device import Device, resolve
from wahwah.physics.engine import OpenSystem, system_from_settings
from wahwah.physics.model import DrivenTransmon, driven_transmon
from wahwah.physics.parameters import with_parameters
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS

OTHER = {"qa": "qb", "qb": "qa"}
# (carrier, envelope, parameters) of the pulses the held-out numbers use
PULSES = (("qa", "drag", "calibrated"), ("qb", "drag", "calibrated"), ("qa", "wahwah", "paper"))
QA_DRAG, QB_DRAG, QA_WAHWAH = PULSES


def member_system(raw: dict, theta: dict[str, float], cfg: dict, settings: dict) -> tuple[Device, OpenSystem]:
    """(device, open system) at the RB bias point of the device mapping ``raw`` with the parameters ``theta``
    written in; ``cfg``: the run's ``rb`` and ``numerics`` sections; ``settings``: resolved decoherence."""
    device = resolve(with_parameters(raw, theta), cfg["rb"]["bias_point"])
    return device, system_from_settings(device, cfg["numerics"], settings)


def gate_set(device: Device, cfg: dict, tg_ns: float, memo: dict | None = None) -> pd.DataFrame:
    """The RB gate-set table (columns of ``results/rb/gates/tg<t>.csv``) of :data:`PULSES` at ``tg_ns``.

    ``cfg``: the run's ``pulses``, ``numerics`` and ``calibration`` sections. ``memo``: rows already
    computed (for this ``cfg``), keyed by what a row depends on (the spec and the driven and spectator
    transmons' operators under its carrier): members that leave both transmons unchanged reuse them.
    """
    table = {(r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]): r
             for r in cfg["pulses"]["table"]}
    levels, dt = cfg["numerics"]["levels"], cfg["numerics"]["dt_ns"]
    memo = {} if memo is None else memo
    rows = []
    for carrier, envelope, params in PULSES:
        for theta in THETAS:
            r = table.get((device.bias_point, float(tg_ns), carrier, envelope, theta), {})
            beta = r.get("beta_ns", 0.5 if carrier == "qa" else 0.7)
            spec = GateSpec(device.bias_point, float(tg_ns), carrier, envelope, theta, params, r.get("Am", 0.0),
                            r.get("fm_MHz", 0.0), beta, beta)
            target = driven_transmon(device, carrier, carrier, levels)
            spectator = driven_transmon(device, OTHER[carrier], carrier, levels)
            key = _row_key(spec, target, spectator, device.lambdas(carrier, carrier, levels))
            if key not in memo:
                memo[key] = _gate_row(device, spec, cfg, target, spectator)
            rows.append(memo[key])
    return pd.DataFrame(rows)


def _row_key(spec: GateSpec, *ops) -> str:
    h = hashlib.sha256(repr(spec).encode())
    for op in ops:
        for a in (op.h0, op.hx, op.hy) if isinstance(op, DrivenTransmon) else (op,):
            h.update(np.ascontiguousarray(a).tobytes())
        if isinstance(op, DrivenTransmon) and op.line is not None:
            h.update(repr(op.line).encode())
    return h.hexdigest()


def _gate_row(device: Device, spec: GateSpec, cfg: dict, target: DrivenTransmon, spectator: DrivenTransmon) -> dict:
    """One row of :func:`gate_set`: the calibrated gate, its own virtual Z and the spectator's phase."""
    dt, tg_ns, carrier = cfg["numerics"]["dt_ns"], spec.tg_ns, spec.target
    gate = calibrate_spec(device, spec, cfg["pulses"], cfg["numerics"], cfg["calibration"]["xtol"])
    own = pulse_virtual_z(target, gate.shape, gate.amplitude, THETAS[spec.theta], dt)
    alpha = induced_phase_rad(spectator, pulse_propagator(spectator, gate.shape, gate.amplitude, dt), tg_ns)
    return {"tg_ns": float(tg_ns), "carrier": carrier, "envelope": spec.envelope, "parameters": spec.parameters,
            "theta": spec.theta, "spectator": OTHER[carrier], "spectator_phase_rad": alpha,
            "spectator_phase_deg": np.rad2deg(alpha), "own_phase_rad": own, "Am": gate.shape.Am,
            "fm_MHz": gate.shape.fm_MHz, "beta_ns": gate.shape.beta_ns, "sigma_ns": gate.shape.sigma,
            "edge_offset": gate.shape.edge_offset, "A_theta_MHz": gate.amplitude * MHZ_PER_RAD_NS,
            "gate_error": gate.gate_error}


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
    rb_index: tuple | None = None  # the RB sequences as indices into the stage's (None: all of them)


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
    index = None
    if not full:
        index = tuple(int(i) for i in next(iter(sequences.values())).subset_index(pred["rb_sequences"]))
        sequences = {k: s.subset(pred["rb_sequences"]) for k, s in sequences.items()}
        qpt_seqs = qpt_seqs.subset(pred["qpt_sequences"])
    return Reduced(tg, tuple(float(t) for t in tbs), float(alt if alt is not None else tg + 4.0),
                   1e3 * rb["span_us"], rb["data_points"], sequences, qpt_seqs, float(qpt["tb_ns"]), tuple(t_idle),
                   index)


RB_CASES = {
    "qb_standard": Case("standard", (QB_DRAG,)),
    "qa_standard": Case("standard", (QA_DRAG,)),
    "alt_drag": Case("alternating", (QA_DRAG, QB_DRAG)),
    "alt_wahwah": Case("alternating", (QA_WAHWAH, QB_DRAG)),
}


def simulate_member(system: OpenSystem, table: pd.DataFrame, reduced: Reduced, cache_dir=None,
                    twin: tuple | None = None) -> dict:
    """Decays (tidy rows of ``run_case``), their per-sequence arrays and the QPT exact outputs of one member
    (``table``: :func:`gate_set`).

    Each pulse's superoperators are computed once: in ``cache_dir`` (the hash-keyed cache, shared by
    members and stages: a member whose parameters leave a pulse's transmon unchanged loads it), or,
    with None, in a cache for the member's lifetime (RB and QPT share them). ``twin``: (Reduced, output)
    of a member with the same device at more counts; where its RB experiments contain this member's
    (:func:`rb_from_twin`), the decays are taken from its per-sequence arrays instead of simulated again.
    """
    if cache_dir is not None:
        return _simulate_member(system, table, reduced, cache_dir, twin)
    with tempfile.TemporaryDirectory() as cache:
        return _simulate_member(system, table, reduced, cache, twin)


def _tbs(case: Case, reduced: Reduced) -> tuple:
    return reduced.standard_tb_ns if case.mode == "standard" else (reduced.alternating_tb_ns,)


def rb_decays(system: OpenSystem, pairs: dict, table: pd.DataFrame, reduced: Reduced,
              simulate=None) -> tuple[pd.DataFrame, dict]:
    """(decays, per-sequence arrays by (case, key)) of :data:`RB_CASES` (``pairs``: ``pulse_pairs``; the
    undriven transmon of standard RB is not simulated: the held-out numbers read fidelities only).
    ``simulate``: :func:`run_case`'s (None: the product engine's; the pair engine's with its system)."""
    rows, arrays = [], {}
    for name, case in RB_CASES.items():
        for tb in _tbs(case, reduced):
            r, a = run_case(system, case, pairs, reduced.rb_sequences, reduced.tg_ns, float(tb), reduced.span_ns,
                            reduced.data_points, compensation(table, case, True), spectators=False,
                            simulate=simulate)
            rows += [{**x, "case": name} for x in r]
            arrays.update({(name, k): v for k, v in a.items()})
    return pd.DataFrame(rows), arrays


def rb_from_twin(reduced: Reduced, twin: Reduced, arrays: dict) -> tuple[pd.DataFrame, dict] | None:
    """(decays, arrays) of ``reduced``'s RB cut out of a twin's per-sequence ``arrays`` (its sequences a
    subset of the twin's, its t_b among the twin's, the same span and data points), else None.

    Exact: every sequence is propagated on its own, so a subset of a batch is the batch of the subset.
    """
    same = (reduced.tg_ns, reduced.alternating_tb_ns, reduced.span_ns, reduced.data_points) == (
        twin.tg_ns, twin.alternating_tb_ns, twin.span_ns, twin.data_points)
    if not same or twin.rb_index is not None or not set(reduced.standard_tb_ns) <= set(twin.standard_tb_ns):
        return None
    index = np.arange(next(iter(twin.rb_sequences.values())).n_sequences) if reduced.rb_index is None \
        else np.array(reduced.rb_index)
    for k, s in reduced.rb_sequences.items():
        full = twin.rb_sequences[k]
        if any(not np.array_equal(v, getattr(full, n)[index]) for n, v in s.__dict__.items() if isinstance(v, np.ndarray)):
            return None
    rows, out = [], {}
    for name, case in RB_CASES.items():
        for tb in _tbs(case, reduced):
            for target in case.carriers:
                key = {**case.rows_for(target), "pauli_set": reduced.rb_sequences[target].pauli_set,
                       "tg_ns": reduced.tg_ns, "tb_ns": float(tb), "ts_ns": 2 * (reduced.tg_ns + float(tb))}
                label = (name, "|".join(str(key[c]) for c in KEY_COLUMNS))
                cut = {k: v if k == "n_pi2" else v[index] for k, v in arrays[label].items()}
                out[label] = cut
                rows += [{**x, "case": name} for x in decay_rows(key, cut)]
    return pd.DataFrame(rows), out


def _simulate_member(system: OpenSystem, table: pd.DataFrame, reduced: Reduced, cache: str, twin) -> dict:
    pairs = pulse_pairs(system, table, cache)
    derived = None if twin is None else rb_from_twin(reduced, twin[0], twin[1]["arrays"])
    if derived is None:
        derived = rb_decays(system, pairs, table, reduced)
    t_idle = np.asarray(reduced.t_idle_ns, float)
    qpt = {"true_idle": simulate_qpt(system, None, t_idle, prep_ns=reduced.tg_ns)["channel_out"]}
    for name, (carrier, env, params) in (("drag_rb", QA_DRAG), ("wahwah_rb", QA_WAHWAH)):
        rows_a = table[(table.carrier == carrier) & (table.envelope == env) & (table.parameters == params)]
        train = qa_train(system, rows_a, reduced.qpt_sequences, reduced.qpt_tb_ns, cache_dir=cache)
        qpt[name] = simulate_qpt(system, None, t_idle, train, prep_ns=reduced.tg_ns)["channel_out"]
    return {"decays": derived[0], "arrays": derived[1], "qpt": qpt, "t_idle_ns": t_idle}
