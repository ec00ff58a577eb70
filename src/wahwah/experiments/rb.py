"""Standard and alternating randomized benchmarking at pulse level (supplement, "Randomized benchmarking").

Standard RB drives one carrier: pulse j starts at j (t_g + t_b). Alternating RB drives
both: carrier ``first`` at j (t_g + t_b), the other centred in each buffer, at
j (t_g + t_b) + t_g + (t_b - t_g)/2 (t_b >= t_g + 4 ns). A step is a Pauli P_k and a pi/2
H_k, each followed by its buffer: t_s = 2 (t_g + t_b). Identities are idles of t_g, and so
are the corrected set's virtual Z_pi gates (their slot keeps its length, so that every
sequence shares one time grid).

Both transmons are simulated in every case (each in its own qubit frame, as the engine
factorises them): every pulse of either carrier acts on both. Virtual Zs (``compensation``
maps (transmon k, carrier c, theta) to alpha, the Rz(alpha) a pulse of c leaves on k): after
each pulse, the later pulses of carrier k get phase + alpha, i.e. Rz(-alpha) undoes it. For
k = c this is the gate's own virtual Z (gates are calibrated up to it), for k != c the
virtual-Z stage's induced phase.
The trunk of each sequence is propagated once; each data point branches off it with its
recovery pulse and last Pauli. Fidelity: the target's population of its ideal level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row
from wahwah.experiments.rb_sequences import PULSE, VIRTUAL_Z, Sequences, ideal_gate, n_max_for
from wahwah.physics.device import TRANSMONS
from wahwah.physics.engine import Batch, GateSuperops, OpenSystem, gate_superops, ideal_gate_superops


@dataclass(frozen=True)
class PulsePair:
    """The pi and pi/2 pulses a carrier uses (superoperators on both transmons)."""

    pi: GateSuperops
    half: GateSuperops

    def gate(self, theta: str) -> GateSuperops:
        return self.pi if theta == "pi" else self.half


@dataclass(frozen=True)
class RBResult:
    """Data points ``n_pi2`` (n_p,) and, per transmon, populations (S, n_p, d) at each of them."""

    n_pi2: np.ndarray
    populations: dict[str, np.ndarray]
    ideal_level: dict[str, np.ndarray]  # per driven transmon (S, n_p)

    def fidelity(self, transmon: str) -> np.ndarray:
        """(S, n_p) population of the ideal final level of a driven transmon."""
        pops = self.populations[transmon]
        lvl = self.ideal_level[transmon]
        return np.take_along_axis(pops, lvl[..., None], axis=-1)[..., 0]

    def leaked(self, transmon: str) -> np.ndarray:
        """(S, n_p) population outside the qubit subspace."""
        return self.populations[transmon][..., 2:].sum(axis=-1)


class Run:
    """Frames, batches and the slot logic of one simulation."""

    def __init__(self, system: OpenSystem, sequences: dict[str, Sequences], pulses: dict[str, PulsePair],
                 compensation: dict, n: int):
        self.system, self.seqs, self.pulses, self.comp = system, sequences, pulses, compensation
        ground = np.zeros(system.levels)
        ground[0] = 1.0
        self.batch = {k: Batch(system, k, ground, n) for k in TRANSMONS}
        self.frame = {c: np.zeros(n) for c in sequences}

    def copy(self) -> "Run":
        out = object.__new__(type(self))
        out.__dict__.update(self.__dict__)
        out.batch = {k: b.copy() for k, b in self.batch.items()}
        out.frame = {c: f.copy() for c, f in self.frame.items()}
        return out

    def gate(self, carrier: str, theta: str, code: np.ndarray, phase: np.ndarray) -> None:
        """One slot of ``carrier``: pulses where code is PULSE, idles elsewhere, virtual Zs in the frame."""
        gate = self.pulses[carrier].gate(theta)
        active = code == PULSE
        drive = phase + self.frame[carrier]
        for b in self.batch.values():
            b.pulse(gate, drive, active)
        self.advance(carrier, theta, code, phase)

    def advance(self, carrier: str, theta: str, code: np.ndarray, phase: np.ndarray) -> None:
        """The frames after a slot of ``carrier``: its virtual Zs and the compensation of its pulses."""
        active = code == PULSE
        self.frame[carrier] = self.frame[carrier] - np.where(code == VIRTUAL_Z, phase, 0.0)
        for k in self.frame:  # the pulse's own virtual Z (k = carrier) and the spectator's compensation
            alpha = self.comp.get((k, carrier, theta), 0.0)
            if alpha:
                self.frame[k] = self.frame[k] + np.where(active, alpha, 0.0)

    def idle(self, duration_ns: float) -> None:
        for b in self.batch.values():
            b.idle(duration_ns)


def simulate_rb(system: OpenSystem, sequences: dict[str, Sequences], pulses: dict[str, PulsePair],
                tb_ns: float, n_points: np.ndarray, compensation: dict | None = None,
                order: tuple[str, ...] | None = None, transmons: tuple[str, ...] = TRANSMONS) -> RBResult:
    """RB of the carriers in ``sequences`` (one: standard, two: alternating in ``order``).

    ``sequences[c]``: the sequences of carrier c (all the same count and n_max);
    ``pulses[c]``: its pulses; ``compensation[(spectator, driven, theta)]``: alpha in rad;
    ``n_points``: the N of the data points (0 <= N <= n_max); ``transmons``: the ones simulated
    (each evolves on its own: leaving one out changes nothing of the others).
    """
    order = tuple(order or sequences)
    run = Run(system, sequences, pulses, compensation or {}, next(iter(sequences.values())).n_sequences)
    run.batch = {k: run.batch[k] for k in transmons}
    return interleave(run, sequences, order, pulses[order[0]].pi.tg_ns, tb_ns, n_points)


def interleave(run: Run, sequences: dict[str, Sequences], order: tuple[str, ...], tg_ns: float, tb_ns: float,
               n_points: np.ndarray) -> RBResult:
    """The slots of :func:`simulate_rb` on ``run`` (a :class:`Run` or one with its interface): each slot of
    every carrier in ``order``, then its gap (t_b alone, (t_b - t_g)/2 alternating)."""
    n_max = min(s.n_max for s in sequences.values())
    gap = tb_ns if len(order) == 1 else (tb_ns - tg_ns) / 2

    def slot(r: Run, role: str, k: int) -> None:
        for c in order:
            code, phase = slot_codes(sequences[c], role)
            r.gate(c, "pi" if role == "pauli" else "pi/2", code[:, k], phase[:, k])
            r.idle(gap)

    return sweep(run, slot, n_points, n_max, sequences)


def slot_codes(s: Sequences, role: str) -> tuple[np.ndarray, np.ndarray]:
    """(gate codes, phases) (S, n_max + 1) of a slot role: pauli, pi2 or recovery."""
    return {"pauli": (s.pauli_code, s.pauli_phase), "pi2": (s.half_code, s.half_phase),
            "recovery": (s.recovery_code, s.recovery_phase)}[role]


def sweep(run: Run, slot, n_points: np.ndarray, n_max: int, sequences: dict[str, Sequences]) -> RBResult:
    """Propagate the trunk P_0 H_1 P_1 ... with ``slot(run, role, k)`` and branch off each data point
    (recovery and last Pauli); populations of every transmon of ``run`` at the points."""
    points = sorted(int(p) for p in n_points)
    pops = {k: [] for k in run.batch}
    for k in range(n_max + 1):
        if k in points:
            branch = run.copy()
            if k > 0:
                slot(branch, "recovery", k)
            slot(branch, "pauli", k)
            for t in run.batch:
                pops[t].append(branch.batch[t].populations())
        if k == max(points):
            break
        if k > 0:
            slot(run, "pi2", k)
        slot(run, "pauli", k)
    idx = np.array(points)
    return RBResult(idx, {t: np.stack(v, axis=1) for t, v in pops.items()},
                    {c: sequences[c].ideal_level[:, idx] for c in sequences if c in run.batch})


def data_points(n_max: int, count: int) -> np.ndarray:
    """``count`` data points N from 0 to n_max, evenly spaced (fewer where they coincide)."""
    return np.unique(np.round(np.linspace(0, n_max, count)).astype(int))



# Columns that identify a case at one t_b in the RB tables (rb_eps.csv, decays.csv).
KEY_COLUMNS = ("target", "mode", "target_envelope", "target_parameters", "other_envelope", "other_parameters",
               "pauli_set", "tg_ns", "tb_ns", "ts_ns")


@dataclass(frozen=True)
class Case:
    """One RB experiment: its mode and the (envelope, parameters) of each driven carrier, in time order."""

    mode: str  # standard | alternating
    drives: tuple[tuple[str, str, str], ...]  # (carrier, envelope, parameters)

    @property
    def carriers(self) -> tuple[str, ...]:
        return tuple(d[0] for d in self.drives)

    def rows_for(self, target: str) -> dict:
        """The key columns of the rb tables for ``target`` (a driven transmon)."""
        mine = next(d for d in self.drives if d[0] == target)
        other = [d for d in self.drives if d[0] != target]
        return {"target": target, "mode": self.mode, "target_envelope": mine[1], "target_parameters": mine[2],
                "other_envelope": other[0][1] if other else "none",
                "other_parameters": other[0][2] if other else "none"}


def rb_cases(drag_parameters: str, wahwah_parameters: list[str]) -> list[Case]:
    """Standard RB of Q_a (DRAG, Wah-Wah per parameter set) and Q_b (DRAG); alternating RB of each
    Q_a pulse kind with Q_b DRAG (Q_a first), which benchmarks both transmons at once."""
    qa = [("qa", "drag", drag_parameters)] + [("qa", "wahwah", p) for p in wahwah_parameters]
    baseline = qb_baseline_case(drag_parameters)
    return ([Case("standard", (d,)) for d in qa] + [baseline]
            + [Case("alternating", (d, baseline.drives[0])) for d in qa])


def buffers(mode: str, tg_ns: float, settings: dict) -> np.ndarray:
    """The scanned t_b (ns) of a mode: ``settings[mode]`` = tb_min_ns (None: t_g + 4), tb_step_ns, points."""
    s = settings[mode]
    tb_min = s["tb_min_ns"] if s["tb_min_ns"] is not None else tg_ns + 4.0
    return tb_min + s["tb_step_ns"] * np.arange(s["points"])


def run_case(system: OpenSystem, case: Case, pulses: dict, sequences: dict[str, Sequences], tg_ns: float,
             tb_ns: float, span_ns: float, n_points: int, compensation: dict,
             spectators: bool = True, simulate=None) -> tuple[list[dict], dict]:
    """Decay rows (one per target and data point) and per-sequence arrays of one case at one t_b.

    ``pulses[(carrier, envelope, parameters)]``: PulsePair; ``sequences[carrier]``: its draws;
    ``spectators`` False: an undriven transmon is not simulated (its P2_other is nan; nothing else changes);
    ``simulate``: a function with :func:`simulate_rb`'s signature (None: it; the pair engine's for the pair).
    """
    n_max = n_max_for(span_ns, tg_ns, tb_ns)
    seqs = {c: sequences[c].truncated(n_max) for c in case.carriers}
    result = (simulate or simulate_rb)(system, seqs, {d[0]: pulses[d] for d in case.drives}, tb_ns, data_points(n_max, n_points),
                         compensation, order=case.carriers, transmons=TRANSMONS if spectators else case.carriers)
    rows, arrays = [], {}
    ts = 2 * (tg_ns + tb_ns)
    for target in case.carriers:
        other = "qb" if target == "qa" else "qa"
        f, p2 = result.fidelity(target), result.leaked(target)
        p2o = result.leaked(other) if other in result.populations else np.full_like(p2, np.nan)
        key = {**case.rows_for(target), "pauli_set": seqs[target].pauli_set, "tg_ns": tg_ns, "tb_ns": tb_ns,
               "ts_ns": ts}
        name = "|".join(str(key[c]) for c in KEY_COLUMNS)
        arrays[name] = {"n_pi2": result.n_pi2, "fidelity": f, "P2_target": p2, "P2_other": p2o}
        rows += decay_rows(key, arrays[name])
    return rows, arrays


def decay_rows(key: dict, arrays: dict) -> list[dict]:
    """Tidy decay rows (means and SEMs over sequences per data point) of one target's per-sequence ``arrays``."""
    f, p2, p2o = arrays["fidelity"], arrays["P2_target"], arrays["P2_other"]
    return [{**key, "n_pi2": int(n), "fidelity_mean": f[:, j].mean(),
             "fidelity_sem": f[:, j].std(ddof=1) / np.sqrt(len(f)) if len(f) > 1 else 0.0,
             "P2_target_mean": p2[:, j].mean(), "P2_other_mean": p2o[:, j].mean(), "n_sequences": len(f)}
            for j, n in enumerate(arrays["n_pi2"])]


def pulse_pairs(system: OpenSystem, table: pd.DataFrame, cache_dir=None) -> dict:
    """(carrier, envelope, parameters) -> PulsePair of the RB gate-set table (results/rb/gates/tg<t>.csv)."""
    out = {}
    for (carrier, env, params), rows in table.groupby(["carrier", "envelope", "parameters"]):
        gates = {r.theta: gate_superops(system, *gate_from_row(r), carrier, cache_dir) for _, r in rows.iterrows()}
        out[(carrier, env, params)] = PulsePair(gates["pi"], gates["pi/2"])
    return out


def compensation(table: pd.DataFrame, case: Case, spectators: bool = True) -> dict:
    """Virtual Zs of a case: each pulse's own (always) and, if ``spectators``, the induced phases."""
    out = {}
    for carrier, env, params in case.drives:
        rows = table[(table.carrier == carrier) & (table.envelope == env) & (table.parameters == params)]
        for _, r in rows.iterrows():
            out[(carrier, carrier, r.theta)] = float(r.own_phase_rad)
            if spectators:
                out[(r.spectator, carrier, r.theta)] = float(r.spectator_phase_rad)
    return out


def ideal_pairs(system: OpenSystem, tg_ns: float) -> dict[str, PulsePair]:
    """Per carrier, ideal pi and pi/2 rotations about x with the system's decoherence (the decoherence limit)."""
    return {c: PulsePair(ideal_gate_superops(system, c, ideal_gate(PULSE, 0.0, np.pi), tg_ns),
                         ideal_gate_superops(system, c, ideal_gate(PULSE, 0.0, np.pi / 2), tg_ns))
            for c in TRANSMONS}


def qb_baseline_case(drag_parameters: str) -> Case:
    """Standard RB of Q_b with its DRAG pulses: the baseline the noise fit uses."""
    return Case("standard", (("qb", "drag", drag_parameters),))
