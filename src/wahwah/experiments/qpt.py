"""Process tomography of idling Q_b (supplement, "Quantum process tomography"; Figs. 4 and S5).

Q_b is prepared by U_n (its calibrated DRAG pulses, from |0>), idles for t_i, is
pre-rotated by V_m (01 and 12 DRAG pulses) and read out. During t_i, Q_a either idles
(``true_idle``) or plays RB pulses back to back (t_b after each, from t = t_g of the
preparation on): Q_a's own sequences, their virtual Zs and the compensation of the phase
each induces on Q_b (later Q_b pulses, the pre-rotations, get phase + alpha). The idle is
filled with as many Q_a pulses as fit; the rest of t_i is free evolution.

Frames: the engine holds Q_b in its qubit frame (level l at l w01). The 12 pre-rotations
are phase-referenced to the carrier at f12, so tomography reconstructs the state in the
frame where |2> rotates at w01 + w12; ``to_tomography_frame`` takes an engine state there.
The six preparations of every sequence run as one batch; at each t_i the fifteen
pre-rotations branch off the trunk.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row
from wahwah.experiments.readout import TransmonPulses
from wahwah.experiments.rb_sequences import (PULSE, VIRTUAL_Z, Sequences, draw_sequences, ideal_gate, n_max_for,
                                             seed_for)
from wahwah.physics.engine import Batch, GateSuperops, OpenSystem, gate_superops
from wahwah.physics.superop import vec

# Preparations U_n and pre-rotations V_m: sequences of (kind, theta, phase) applied left to right,
# kind "01" or "12" (the transition), theta in rad, phase in rad (x: 0, y: pi/2, negative angle: + pi).
X, Y, MX, MY = 0.0, np.pi / 2, np.pi, 1.5 * np.pi
PREPARATIONS = {"I": (), "Rx(pi)": (("01", np.pi, X),), "Rx(pi/2)": (("01", np.pi / 2, X),),
                "Rx(-pi/2)": (("01", np.pi / 2, MX),), "Ry(pi/2)": (("01", np.pi / 2, Y),),
                "Ry(-pi/2)": (("01", np.pi / 2, MY),)}
PRE_ROTATIONS = {
    "I": (), "Rx01(pi/2)": (("01", np.pi / 2, X),), "Rx01(-pi/2)": (("01", np.pi / 2, MX),),
    "Ry01(pi/2)": (("01", np.pi / 2, Y),), "Ry01(-pi/2)": (("01", np.pi / 2, MY),), "Rx01(pi)": (("01", np.pi, X),),
    "Rx12(pi/2)": (("12", np.pi / 2, X),), "Rx12(-pi/2)": (("12", np.pi / 2, MX),),
    "Ry12(pi/2)": (("12", np.pi / 2, Y),), "Ry12(-pi/2)": (("12", np.pi / 2, MY),),
    # "Rx01(pi) R12(theta)" in time order: the 01 pi first maps rho_02 onto rho_12, which the 12
    # rotation then reads (in the other order rho_02 would never be measured and R_6q, R_7q undetermined)
    "Rx01(pi)Rx12(pi/2)": (("01", np.pi, X), ("12", np.pi / 2, X)),
    "Rx01(pi)Rx12(-pi/2)": (("01", np.pi, X), ("12", np.pi / 2, MX)),
    "Rx01(pi)Ry12(pi/2)": (("01", np.pi, X), ("12", np.pi / 2, Y)),
    "Rx01(pi)Ry12(-pi/2)": (("01", np.pi, X), ("12", np.pi / 2, MY)),
    "Rx01(pi)Rx12(pi)": (("01", np.pi, X), ("12", np.pi, X)),
}


def ideal_unitary(steps: tuple, levels: int = 3) -> np.ndarray:
    """The ideal unitary (levels x levels) of a preparation or pre-rotation, in the tomography frame."""
    u = np.eye(levels, dtype=complex)
    for kind, theta, phase in steps:
        g = np.eye(levels, dtype=complex)
        block = slice(0, 2) if kind == "01" else slice(1, 3)
        g[block, block] = ideal_gate(PULSE, phase, theta)
        u = g @ u
    return u


def to_tomography_frame(rho: np.ndarray, offset_rad_ns: float, t_ns: float) -> np.ndarray:
    """Engine (qubit-frame) density matrices (..., d, d) at time t in the tomography frame.

    A 12 pulse at time t acts in the qubit frame as W(t)^dagger V W(t), V its fixed-axis
    rotation, W(t) = diag(1, 1, e^{-i o t}, ...) with o = w01 - w12 (``offset_rad_ns``, the
    qb12 carrier's offset); so tomography sees W(T) rho W(T)^dagger at the pre-rotation time T.
    """
    d = rho.shape[-1]
    w = np.ones(d, dtype=complex)
    w[2:] = np.exp(-1j * offset_rad_ns * t_ns * (np.arange(2, d) - 1))
    return w[:, None] * rho * w.conj()[None, :]


def _key(kind: str, theta: float) -> tuple[str, str]:
    """The readout stage's pulse key (transition, "pi" | "pi/2") of a rotation by ``theta`` rad."""
    return kind, "pi" if np.isclose(theta, np.pi) else "pi/2"


@dataclass(frozen=True)
class QaTrain:
    """Q_a's RB pulses during the idle: its sequences, pi and pi/2 pulses, virtual Zs (rad) by theta."""

    sequences: Sequences
    pi: GateSuperops
    half: GateSuperops
    own: dict  # theta -> Q_a's own virtual Z
    on_qb: dict  # theta -> the induced Q_b phase, compensated on Q_b's frame (0: off)
    tb_ns: float


class _Trunk:
    """Batches of Q_b states (one row per sequence x input) sharing the sequences' frames and Q_a pulses."""

    def __init__(self, batch: Batch, seq_of: np.ndarray, frame_b: np.ndarray):
        self.batch, self.seq_of, self.frame_b = batch, seq_of, frame_b

    def qa_pulse(self, train: QaTrain, j: int, frame_a: np.ndarray) -> None:
        """Q_a's j-th pulse (P_0 H_1 P_1 ...: even j Paulis, odd j pi/2) and its buffer, seen by Q_b."""
        s, k, half = train.sequences, (j + 1) // 2, j % 2 == 1
        code = (s.half_code if half else s.pauli_code)[self.seq_of, k]
        phase = (s.half_phase if half else s.pauli_phase)[self.seq_of, k]
        active = code == PULSE
        self.batch.pulse(train.half if half else train.pi, phase + frame_a[self.seq_of], active)
        self.frame_b = self.frame_b + np.where(active, train.on_qb["pi/2" if half else "pi"], 0.0)
        self.batch.idle(train.tb_ns)

    def after_idle(self, t_ns: float) -> "_Trunk":
        """A copy idled until time ``t_ns``."""
        b = self.batch.copy()
        b.idle(t_ns - b.t)
        return _Trunk(b, self.seq_of, self.frame_b.copy())

    def rotate(self, pulses: TransmonPulses, steps: tuple) -> tuple[Batch, np.ndarray]:
        """A copy after the Q_b pulses ``steps`` (with the frame and each gate's own virtual Z)."""
        b, frame = self.batch.copy(), self.frame_b.copy()
        for kind, theta, phase in steps:
            key = _key(kind, theta)
            b.pulse(pulses.gates[key], phase + frame)
            frame = frame + pulses.virtual_z[key]
        return b, frame


def pre_rotated_populations(trunk: _Trunk, pulses: TransmonPulses) -> list[np.ndarray]:
    """Populations (n, d) after each pre-rotation V_m (:data:`PRE_ROTATIONS` order) of the trunk's states.

    Each distinct head of the rotations (all but the last pulse: none, or the 01 pi of the five
    two-pulse ones) is propagated once, and the last pulse only into populations
    (``Batch.pulse_populations``): the same numbers as ``rotate`` then ``populations``, to rounding.
    """
    heads, out = {(): (trunk.batch, trunk.frame_b)}, []
    for steps in PRE_ROTATIONS.values():
        if not steps:
            out.append(trunk.batch.populations())
            continue
        if steps[:-1] not in heads:
            heads[steps[:-1]] = trunk.rotate(pulses, steps[:-1])
        batch, frame = heads[steps[:-1]]
        kind, theta, phase = steps[-1]
        out.append(batch.pulse_populations(pulses.gates[_key(kind, theta)], phase + frame))
    return out


def _qa_frames(train: QaTrain, j: int, frame_a: np.ndarray) -> np.ndarray:
    """Q_a's frame (per sequence) after its j-th pulse: its own virtual Z and the Pauli virtual Zs."""
    s, k, half = train.sequences, (j + 1) // 2, j % 2 == 1
    code = (s.half_code if half else s.pauli_code)[:, k]
    phase = (s.half_phase if half else s.pauli_phase)[:, k]
    return frame_a - np.where(code == VIRTUAL_Z, phase, 0.0) + np.where(code == PULSE, train.own[
        "pi/2" if half else "pi"], 0.0)


def simulate_qpt(system: OpenSystem, pulses: TransmonPulses | None, t_idle_ns: np.ndarray,
                 train: QaTrain | None = None, levels_out: int = 3, prep_ns: float | None = None) -> dict:
    """Tomography data of Q_b idling for each t_i (ns), per sequence of Q_a (one for true idling).

    Returns ``populations`` (n_seq, n_t, 15, 6, levels_out) after preparation U_n, idle and
    pre-rotation V_m (levels >= levels_out - 1 counted as the last: the readout sees them as |2>),
    ``channel_out`` (n_seq, n_t, 4, d, d): the states the supplement's input basis P2_q (set at the
    end of the preparation slot) evolves into, in the tomography frame (the exact process), and
    ``t_idle_ns``. ``pulses`` None: the exact process only (no ``populations``), its preparation
    slot ``prep_ns`` long (the Q_b pulses' t_g).
    """
    n_seq = 1 if train is None else train.sequences.n_sequences
    d = system.levels
    tg = pulses.gates[("01", "pi")].tg_ns if pulses is not None else float(prep_ns)
    ground = np.zeros(d)
    ground[0] = 1.0
    n_prep = len(PREPARATIONS)
    exact = Batch(system, "qb", ground, n_seq * 4)
    exact.v = np.repeat(exact_inputs(d)[None], n_seq, axis=0).reshape(n_seq * 4, 1, d * d).repeat(
        len(system.weights["qb"]), axis=1)
    exact.t = tg
    trunks = [_Trunk(exact, np.repeat(np.arange(n_seq), 4), np.zeros(n_seq * 4))]
    if pulses is not None:
        prep = Batch(system, "qb", ground, n_seq * n_prep)
        which = np.tile([-1 if not s else (0 if np.isclose(s[0][1], np.pi) else 1) for s in PREPARATIONS.values()],
                        n_seq)
        phase = np.tile([s[0][2] if s else 0.0 for s in PREPARATIONS.values()], n_seq)
        prep.pulse_select([pulses.gates[("01", "pi")], pulses.gates[("01", "pi/2")]], which, phase)
        own = np.where(which == 0, pulses.virtual_z[("01", "pi")],
                       np.where(which == 1, pulses.virtual_z[("01", "pi/2")], 0.0))
        trunks.append(_Trunk(prep, np.repeat(np.arange(n_seq), n_prep), own))
    frame_a = np.zeros(n_seq)
    slot = None if train is None else train.pi.tg_ns + train.tb_ns
    done, pops, outs = 0, [], []
    times = np.sort(np.asarray(t_idle_ns, float))
    offset = system.offset("qb", "qb12")
    for t_i in times:
        n_fit = 0 if train is None else min(int(np.floor(t_i / slot + 1e-9)), 2 * train.sequences.n_max + 1)
        while done < n_fit:
            for trunk in trunks:
                trunk.qa_pulse(train, done, frame_a)
            frame_a = _qa_frames(train, done, frame_a)
            done += 1
        here = [trunk.after_idle(tg + t_i) for trunk in trunks]  # branches: the trunk goes on with Q_a's pulses
        if pulses is not None:
            per_v = []
            for p in pre_rotated_populations(here[1], pulses):
                p = np.concatenate([p[:, : levels_out - 1], p[:, levels_out - 1:].sum(axis=1, keepdims=True)], axis=1)
                per_v.append(p.reshape(n_seq, n_prep, levels_out))
            pops.append(np.stack(per_v, axis=1))
        rho = np.einsum("m,nmi->ni", system.weights["qb"], here[0].batch.v).reshape(n_seq * 4, d, d).swapaxes(-1, -2)
        rho = _undo_frame(rho, here[0].frame_b).reshape(n_seq, 4, d, d)
        outs.append(to_tomography_frame(rho, offset, tg + t_i))
    out = {"t_idle_ns": times, "channel_out": np.stack(outs, axis=1)}
    if pulses is not None:
        out["populations"] = np.stack(pops, axis=1)
    return out


def _embed(m: np.ndarray, levels: int) -> np.ndarray:
    out = np.zeros((levels, levels), dtype=complex)
    out[: m.shape[0], : m.shape[1]] = m
    return out


def qpt_bases(levels: int) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(input P2 embedded in d levels, output P3 embedded in d levels), as in the supplement."""
    s = 1 / np.sqrt(2)
    p2 = [np.diag([1, 0]), np.diag([0, 1]), s * np.array([[0, 1], [1, 0]]), s * np.array([[0, -1j], [1j, 0]])]
    p3 = [np.diag([1, 0, 0]), np.diag([0, 1, 0]), np.diag([0, 0, 1])]
    for i, j in ((0, 1), (0, 2), (1, 2)):
        x = np.zeros((3, 3), dtype=complex)
        y = np.zeros((3, 3), dtype=complex)
        x[i, j] = x[j, i] = s
        y[i, j], y[j, i] = -1j * s, 1j * s
        p3 += [x, y]
    return [_embed(np.asarray(m, complex), levels) for m in p2], [_embed(m, levels) for m in p3]


def _undo_frame(rho: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """The state the next pulses see: a frame f (later pulses get phase + f) acts as D(f)^dagger rho D(f).

    D(f) = exp(i f n); this is where the virtual-Z compensation of the induced phases enters the exact process.
    """
    d = rho.shape[-1]
    phase = np.exp(-1j * frame[:, None] * np.arange(d)[None, :])  # D(f)^dagger diagonal
    return phase[:, :, None] * rho * phase.conj()[:, None, :]


def exact_inputs(levels: int) -> np.ndarray:
    """vec of the supplement's input basis P2_q embedded in ``levels`` (4, d^2): the exact channel's inputs."""
    return np.array([vec(q) for q in qpt_bases(levels)[0]])


def qa_train(system: OpenSystem, rows: pd.DataFrame, sequences: Sequences, tb_ns: float, compensate: bool = True,
             cache_dir=None) -> QaTrain:
    """Q_a's RB pulse train of one pulse kind from the RB gate-set table rows (pi and pi/2)."""
    by = {r.theta: r for _, r in rows.iterrows()}
    sops = {th: gate_superops(system, *gate_from_row(r), "qa", cache_dir) for th, r in by.items()}
    return QaTrain(sequences, sops["pi"], sops["pi/2"], {th: float(r.own_phase_rad) for th, r in by.items()},
                   {th: float(r.spectator_phase_rad) if compensate else 0.0 for th, r in by.items()}, tb_ns)


def qa_sequences(qpt: dict, tg_ns: float, t_idle_max_ns: float) -> Sequences:
    """Q_a's RB sequences during the idle (config ``qpt``: trains x randomisations, seed), long enough for t_i."""
    n_max = n_max_for(t_idle_max_ns + tg_ns + qpt["tb_ns"], tg_ns, qpt["tb_ns"]) + 1
    return draw_sequences("qa", "experiment", n_max, qpt["trains"], qpt["randomisations"],
                          seed_for(qpt["seed"], "qa", "experiment"))


def scenarios(rb_gates: pd.DataFrame, drag_parameters: str, wahwah_parameters: list[str]) -> dict:
    """(scenario, parameters) -> Q_a rows (pi, pi/2) of the RB gate set, None for true idling."""
    def rows(envelope, params):
        return rb_gates[(rb_gates.carrier == "qa") & (rb_gates.envelope == envelope) & (rb_gates.parameters == params)]

    out = {("true_idle", "none"): None, ("drag_rb", drag_parameters): rows("drag", drag_parameters)}
    out.update({("wahwah_rb", w): rows("wahwah", w) for w in wahwah_parameters})
    return out
