"""Exact RB quantities of a gate set: leakage and seepage per step, decay eigenvalues, asymptote (issue 19, §1).

Estimator-free ground truth beside every RB fit, from the same superoperators the RB stage
simulates. For a target transmon k the random gates are averaged exactly as the sequences draw
them (``experiments.rb_sequences``): its own Paulis and pi/2 pulses with their probabilities, the
recovery R_N (identity at a pole, else one of the two pi/2 pulses that reach a pole), the other
carrier's pulses, every buffer, and the virtual Zs (each pulse's own, the corrected set's Z_pi,
the induced-phase compensation). States are kept in the target's *stripped frame* (its running
virtual-Z phase removed), where its own pulse of drive phase phi is Ad(D(-a)) S(phi), a the
compensation its carrier leaves on k, D(a) = exp(i a n), and a virtual Z is Ad(D(a)).

The other carrier's pulse reaches k with phase phi_c + Theta (Theta: frames and the carriers' time
offset), phi_c uniform over {0, pi/2, pi, 3 pi/2} and drawn afresh for every pulse: its average is
the Z4 twirl of S. We keep its U(1) part (the elements that conserve the coherence order n_i - n_j),
independent of Theta; the Z4 twirl adds elements changing the order by +-4 (two-photon coherences,
none for three levels), whose largest size is reported as ``twirl_residual``. Pulses of the other
carrier thus carry no interference between them, as the drawn phases average it away.

Two representations of the same averaged dynamics (M noise members x d^2 Liouville space; with a
correlation time the members' jumps are inside every slot, as in the engine):

* pole tracking: the state conditioned on the ideal qubit state, one of the six poles (6, M d^2);
  linear through the recovery, so it gives the exact expected decay F(N) of infinitely many
  sequences (``exact_decay``), quasi-static members held through each sequence;
* the twirl T = avg conj(C_g) (x) E_g (C_g the ideal qubit superoperator), whose return
  w^T T^N w is the N-step process fidelity. One step (pi/2 slots, then Pauli slots) collapsed over
  the noise members (the member states start and end stationary-weighted: the averaged channel of
  one step) gives, in the Pauli basis of the ideal factor, the trivial block (the averaged channel
  E_bar itself) and the adjoint block.

From E_bar: the leakage rate L1 = Tr[P_L E_bar(P_C / 2)] and seepage L2 = Tr[P_C E_bar(P_L / d_L)]
per step (Wood & Gambetta, PRA 97, 032306 (2018), eqs. 3-4), lambda_leak (the non-stationary mode of
E_bar with the largest weight in Tr[P_C E_bar^N(P_C)]; 1 - L1 - L2 when the leakage is
state-independent). From the adjoint block: lambda_dep, its mode with the largest weight in the
return; the paper's fit F = 1/2 e^(-alpha N) + ... identifies e^(-alpha) = |lambda_dep| if exact,
so eps_exact = (1 - |lambda_dep|) / 2. subspace_error = 1 - F_avg with F_avg = (d1 F_pro + 1 - L1) /
(d1 + 1) (W&G eq. 15), F_pro = w^T T w / d1^2 the process fidelity of the averaged step in the
computational subspace. A_predicted: F(N -> infinity) of the averaged channel's pole dynamics.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd

from wahwah.analysis.rb import MODELS, fit_decays
from wahwah.experiments.rb import KEY_COLUMNS, PulsePair, buffers, compensation, data_points
from wahwah.experiments.rb_sequences import (HALF_CHOICES, IDENTITY, PAULI_SETS, PULSE, VIRTUAL_Z, ideal_gate,
                                             n_max_for, phase_of)
from wahwah.physics.engine import Batch, OpenSystem
from wahwah.physics.superop import frame_phase_exponents, frame_phases

_H = 1 / np.sqrt(2)
# Poles of the Bloch sphere as qubit kets: +z (level 0), -z (level 1), +x, -x, +y, -y.
POLES = np.array([[1, 0], [0, 1], [_H, _H], [_H, -_H], [_H, 1j * _H], [_H, -1j * _H]], dtype=complex)
EQUATOR = np.array([False, False, True, True, True, True])
THETA_OF_ROLE = {"pauli": "pi", "pi2": "pi/2", "recovery": "pi/2"}
# Pauli basis of the qubit Liouville space (column stacking), normalised: I, X, Y, Z.
_PAULI = [np.eye(2), np.array([[0, 1], [1, 0]]), np.array([[0, -1j], [1j, 0]]), np.diag([1.0, -1.0])]
PAULI_BASIS = np.array([p.T.reshape(-1) for p in _PAULI], dtype=complex).T * _H  # (4, 4), columns vec(P)/sqrt2


def pole_map(u: np.ndarray) -> np.ndarray:
    """perm[p]: the pole U|p> (up to a phase) of each pole p, for a Clifford qubit unitary ``u``."""
    overlap = np.abs(POLES.conj() @ (u @ POLES.T)) ** 2  # (image pole, source pole)
    perm = overlap.argmax(axis=0)
    if not np.allclose(overlap[perm, np.arange(6)], 1.0, atol=1e-9):
        raise ValueError("the gate does not map poles to poles")
    return perm


def ideal_superop(u: np.ndarray) -> np.ndarray:
    """Column-stacked superoperator (4, 4) of rho -> U rho U^dagger on the qubit."""
    return np.kron(u.conj(), u)


@dataclass(frozen=True)
class Choice:
    """One way a slot of the target's own carrier can go: probability per source pole (6,), the pole
    permutation and ideal superoperator of its ideal gate, and its channel diag(left) channel diag(right)
    (n, n) on M x d^2. Choices that differ only in frame phases share ``channel`` (the same array):
    a pulse of drive phase phi is Ad(D(phi)) S(0) Ad(D(-phi)), a virtual Z Ad(D(a)) idle; ``left`` and
    ``right`` (n,) are those diagonal frames, None for the identity."""

    prob: np.ndarray
    perm: np.ndarray
    ideal: np.ndarray
    channel: np.ndarray
    left: np.ndarray | None = None
    right: np.ndarray | None = None

    @property
    def dense(self) -> np.ndarray:
        """The choice's channel (n, n)."""
        out = self.channel if self.left is None else self.left[:, None] * self.channel
        return out if self.right is None else out * self.right[None, :]


@dataclass(frozen=True)
class Own:
    """A slot of the target's own carrier: a sum over its ``choices``.

    ``sectors``: index arrays (into n) of equal frame order n_i - n_j, on each of which every choice's
    ``right`` is constant (or None: no fast path). A group sharing a channel S then reads S once for all
    its choices: S diag(right_c) x = sum_s right_c[s] S[:, s] x[s] (``_applied``)."""

    choices: tuple[Choice, ...]
    sectors: tuple[np.ndarray, ...] | None = None
    _cache: dict = field(default_factory=dict, repr=False, compare=False)


@dataclass(frozen=True)
class Fixed:
    """A slot that does not move the ideal state (another carrier's averaged slot, an idle): one channel.

    ``blocks``: (indices, channel[indices, indices]) per frame-order sector when the channel conserves the
    order exactly (its other elements all 0: idles, twirled pulses); None: applied dense."""

    channel: np.ndarray
    blocks: tuple[tuple[np.ndarray, np.ndarray], ...] | None = None


def blocked(channel: np.ndarray, sectors: tuple[np.ndarray, ...], off: np.ndarray | None = None) -> Fixed:
    """Fixed(channel) with its order blocks if every element outside them (``off``, (n, n) bool) is exactly 0."""
    if off is None:
        label = np.empty(len(channel), dtype=int)
        for i, idx in enumerate(sectors):
            label[idx] = i
        off = label[:, None] != label[None, :]
    if np.any(channel[off]):
        return Fixed(channel)
    return Fixed(channel, tuple((idx, np.ascontiguousarray(channel[np.ix_(idx, idx)])) for idx in sectors))


def _product(later: Fixed, earlier: Fixed) -> Fixed:
    """The fixed slot ``earlier`` then ``later`` (block by block when both have blocks)."""
    if later.blocks is None or earlier.blocks is None:
        return Fixed(later.channel @ earlier.channel)
    blocks = tuple((idx, a @ b) for (idx, a), (_, b) in zip(later.blocks, earlier.blocks))
    channel = np.zeros(later.channel.shape, dtype=np.result_type(later.channel, earlier.channel))
    for idx, b in blocks:
        channel[np.ix_(idx, idx)] = b
    return Fixed(channel, blocks)


SECTORS_FROM = 128  # n from which Channels applies its slots by frame-order sectors


def _times(channel: np.ndarray, x: np.ndarray) -> np.ndarray:
    """channel (n, n) on axis 1 of x (P, n, ...)."""
    return np.matmul(channel, x) if x.ndim == 3 else (channel @ x.T).T


def _fixed_times(slot: Fixed, x: np.ndarray) -> np.ndarray:
    """A fixed slot's channel on axis 1 of x (P, n, ...), block by block where it has ``blocks``."""
    if slot.blocks is None:
        return _times(slot.channel, x)
    out = np.empty(x.shape, dtype=np.result_type(x, slot.channel))
    for idx, block in slot.blocks:
        out[:, idx] = _times(block, x[:, idx])
    return out


def _along(v: np.ndarray | None, x: np.ndarray) -> np.ndarray:
    """x (P, n, ...) times the diagonal v (n,) on axis 1 (v None: the identity)."""
    return x if v is None else x * v.reshape((1, -1) + (1,) * (x.ndim - 2))


def _active(slot: Own) -> list[list[Choice]]:
    """The choices of nonzero probability, grouped by shared channel (one matrix product per group)."""
    groups: dict[int, list[Choice]] = {}
    for c in slot.choices:
        if np.any(c.prob):
            groups.setdefault(id(c.channel), []).append(c)
    return list(groups.values())


def _sector_phases(slot: Own, group: list[Choice]) -> tuple[list[np.ndarray], np.ndarray]:
    """(channel's column blocks per sector, right frame (choices, sectors)) of a group (memoised)."""
    key = tuple(id(c) for c in group)
    if key not in slot._cache:
        s = group[0].channel
        phases = np.array([[1.0 if c.right is None else c.right[idx[0]] for idx in slot.sectors] for c in group])
        slot._cache[key] = [np.ascontiguousarray(s[:, idx]) for idx in slot.sectors], phases.astype(complex)
    return slot._cache[key]


def _applied(slot: Own, x: np.ndarray) -> list[tuple[Choice, np.ndarray]]:
    """(choice, its channel on axis 1 of x (P, n, ...)) for the active choices of an own slot; the channel
    each group shares is read once for all its choices (by sectors where the slot has them)."""
    out = []
    for group in _active(slot):
        if all(c.right is None for c in group):
            y = _times(group[0].channel, x)
            parts = [y] * len(group)
        elif slot.sectors is None:
            parts = np.split(_times(group[0].channel, np.concatenate([_along(c.right, x) for c in group])),
                             len(group))
        else:
            columns, phases = _sector_phases(slot, group)
            z = np.stack([_times(col, x[:, idx]) for col, idx in zip(columns, slot.sectors)])
            parts = list((phases @ z.reshape(len(columns), -1)).reshape((len(group),) + z.shape[1:]))
        out += [(c, _along(c.left, part)) for c, part in zip(group, parts)]
    return out


def apply_poles(slot, x: np.ndarray) -> np.ndarray:
    """Pole-tracked states x (6, n) or (6, n, c) after ``slot``."""
    if isinstance(slot, Fixed):
        return _fixed_times(slot, x)
    out = np.zeros_like(x)
    for c, y in _applied(slot, x):
        out[c.perm] += y * c.prob.reshape((6,) + (1,) * (x.ndim - 1))
    return out


def pull_back(slot, f: np.ndarray) -> np.ndarray:
    """A linear functional f (6, n) of pole-tracked states after ``slot``, as a functional of those before."""
    if isinstance(slot, Fixed):
        if slot.blocks is None:
            return f @ slot.channel
        out = np.empty(f.shape, dtype=np.result_type(f, slot.channel))
        for idx, block in slot.blocks:
            out[:, idx] = f[:, idx] @ block
        return out
    out = np.zeros(f.shape, dtype=complex)
    for group in _active(slot):
        rows = np.concatenate([f[c.perm] if c.left is None else f[c.perm] * c.left for c in group])
        y = rows @ group[0].channel
        for c, part in zip(group, np.split(y, len(group))):
            out += c.prob[:, None] * (part if c.right is None else part * c.right)
    return out


def apply_twirl(slot, x: np.ndarray) -> np.ndarray:
    """Twirl-space states x (4, n, c) after ``slot`` (constant probabilities only: not the recovery)."""
    if isinstance(slot, Fixed):
        return _fixed_times(slot, x)
    out = np.zeros_like(x)
    for c, y in _applied(slot, x):
        out += float(c.prob[0]) * np.tensordot(c.ideal.conj(), y, axes=(1, 0))
    return out


def role_choices(pauli_set: str, role: str) -> list[tuple[int, float, np.ndarray]]:
    """(gate code, phase rad, probability per source pole (6,)) of a slot role: pauli, pi2 or recovery."""
    if role == "pauli":
        return [(code, phase_of(code, axis, sign), np.full(6, p)) for code, axis, sign, p in PAULI_SETS[pauli_set]]
    if role == "pi2":
        return [(code, phase_of(code, axis, sign), np.full(6, 1 / len(HALF_CHOICES))) for code, axis, sign in
                HALF_CHOICES]
    out = [(IDENTITY, 0.0, (~EQUATOR).astype(float))]  # at a pole: the identity
    for code, axis, sign in HALF_CHOICES:
        phase = phase_of(code, axis, sign)
        reaches = ~EQUATOR[pole_map(ideal_gate(code, phase, np.pi / 2))]
        out.append((code, phase, np.where(EQUATOR & reaches, 0.5, 0.0)))  # two of the four reach a pole
    return out


@lru_cache(maxsize=None)
def pole_transition(pauli_set: str, role: str) -> np.ndarray:
    """Transition matrix (6, 6) of the ideal pole over a slot of ``role`` (column: the source pole)."""
    out = np.zeros((6, 6))
    theta = np.pi if role == "pauli" else np.pi / 2
    for code, phase, prob in role_choices(pauli_set, role):
        out[pole_map(ideal_gate(code, phase, theta)), np.arange(6)] += prob
    out.setflags(write=False)
    return out


def pole_chain(pauli_set: str, role: str, q: np.ndarray) -> np.ndarray:
    """Distribution (6,) of the ideal pole after a slot of ``role`` from distribution ``q``."""
    return pole_transition(pauli_set, role) @ q


class Channels:
    """The joint (member x Liouville) channels of target ``transmon`` under the pulses of a case.

    ``pulses[c]``: the PulsePair carrier c plays; ``compensation[(k, c, theta)]``: the virtual Z
    (rad) a pulse of c leaves on k (``experiments.rb.compensation``).
    """

    def __init__(self, system: OpenSystem, transmon: str, pulses: dict[str, PulsePair], compensation: dict):
        self.system, self.k, self.pulses, self.comp = system, transmon, pulses, compensation
        self.d2 = system.levels**2
        self.m = len(system.weights[transmon])
        self.n = self.m * self.d2
        self.basis = np.eye(self.n, dtype=complex).reshape(self.n, self.m, self.d2)
        order = np.tile(frame_phase_exponents(system.levels), self.m)
        self.delta_order = order[:, None] - order[None, :]
        self.sectors = tuple(np.flatnonzero(order == o) for o in np.unique(order))  # equal frame order
        self.off = self.delta_order != 0  # the elements outside the sectors' blocks
        if self.n < SECTORS_FROM:  # small spaces: dense products are cheaper than the per-sector calls
            self.sectors = None
        self._memo: dict = {}

    def _matrix(self, v: np.ndarray) -> np.ndarray:
        return v.reshape(self.n, self.n).T

    def frame(self, angle: float) -> np.ndarray:
        """Ad(D(angle)) (diagonal, n)."""
        return np.tile(frame_phases(self.system.levels, angle), self.m)

    def idle(self, duration_ns: float) -> np.ndarray:
        if duration_ns <= 0:
            return np.eye(self.n, dtype=complex)
        key = ("idle", round(duration_ns, 9))
        if key not in self._memo:
            self._memo[key] = self._matrix(self.system.idle_apply(self.k, duration_ns, self.basis))
        return self._memo[key]

    def pulse(self, carrier: str, theta: str, phase: float) -> np.ndarray:
        """A pulse of ``carrier`` with drive phase ``phase`` at t = 0, then its compensation on the target."""
        key = ("pulse", carrier, theta, round(phase, 12))
        if key not in self._memo:
            batch = Batch(self.system, self.k, np.eye(self.system.levels)[0], self.n)
            batch.v = self.basis.copy()
            batch.pulse(self.pulses[carrier].gate(theta), np.full(self.n, phase))
            alpha = self.comp.get((self.k, carrier, theta), 0.0)
            self._memo[key] = self.frame(-alpha)[:, None] * self._matrix(batch.v)
        return self._memo[key]

    def twirled(self, carrier: str, theta: str) -> tuple[np.ndarray, float]:
        """Another carrier's pulse averaged over its random phase: (U(1) part, largest Z4 element dropped)."""
        s = self.pulse(carrier, theta, 0.0)
        keep = self.delta_order == 0
        z4 = (np.abs(self.delta_order) % 4 == 0) & ~keep
        return np.where(keep, s, 0.0), float(np.abs(s[z4]).max()) if z4.any() else 0.0

    def slots(self) -> dict:
        """Memo of slots built from the matrices in ``_memo``: a fresh one whenever ``_memo`` is replaced (a copy
        of these channels under other virtual Zs, ``analysis.anatomy.recompensated``)."""
        if getattr(self, "_slots_of", None) is not self._memo:
            self._slots_of, self._slots = self._memo, {}
        return self._slots

    def fixed(self, key, channel) -> Fixed:
        """``blocked(channel)``, memoised under ``key`` (None: not memoised); dense without sectors."""
        if self.sectors is None:
            return Fixed(channel)
        if key is None:
            return blocked(channel, self.sectors, self.off)
        if ("fixed", key) not in self.slots():
            self.slots()[("fixed", key)] = blocked(channel, self.sectors, self.off)
        return self.slots()[("fixed", key)]

    def own_slot(self, pauli_set: str, role: str, tg_ns: float) -> Own:
        """The target's own slot of ``role`` (memoised: its sector blocks are read once)."""
        key = ("own", pauli_set, role, round(tg_ns, 9))
        if key not in self.slots():
            self.slots()[key] = self._own_slot(pauli_set, role, tg_ns)
        return self.slots()[key]

    def _own_slot(self, pauli_set: str, role: str, tg_ns: float) -> Own:
        theta = THETA_OF_ROLE[role]
        choices = []
        for code, phase, prob in role_choices(pauli_set, role):
            u = ideal_gate(code, phase, np.pi if theta == "pi" else np.pi / 2)
            if code == PULSE:  # Ad(D(phase)) S(0) Ad(D(-phase)): one propagation for every phase
                f = self.frame(phase)
                choice = Choice(prob, pole_map(u), ideal_superop(u), self.pulse(self.k, theta, 0.0), f, f.conj())
            elif code == VIRTUAL_Z:
                choice = Choice(prob, pole_map(u), ideal_superop(u), self.idle(tg_ns), self.frame(phase))
            else:
                choice = Choice(prob, pole_map(u), ideal_superop(u), self.idle(tg_ns))
            choices.append(choice)
        constant = self.sectors is not None and all(
            c.right is None or all(np.all(c.right[idx] == c.right[idx[0]]) for idx in self.sectors) for c in choices)
        return Own(tuple(choices), self.sectors if constant else None)

    def other_slot(self, carrier: str, role: str, pulse_probability: float, tg_ns: float) -> tuple[np.ndarray, float]:
        """(channel, twirl residual) of a slot of another carrier that pulses with ``pulse_probability``."""
        twirl, residual = self.twirled(carrier, THETA_OF_ROLE[role])
        return pulse_probability * twirl + (1 - pulse_probability) * self.idle(tg_ns), pulse_probability * residual


def pulse_probability(pauli_set: str, role: str, equator: float = 1.0) -> float:
    """Probability that a slot of ``role`` plays a pulse (recovery: the ideal state on the equator)."""
    if role == "pi2":
        return 1.0
    if role == "recovery":
        return float(equator)
    return float(sum(p for code, _, _, p in PAULI_SETS[pauli_set] if code == PULSE))


@dataclass
class CaseModel:
    """Slots of one RB case for one target at one t_b: the pieces of every prediction."""

    channels: Channels
    order: tuple[str, ...]
    pauli_set: str
    tg_ns: float
    gap_ns: float
    residual: float = 0.0
    _roles: dict = field(default_factory=dict, repr=False)

    def role(self, role: str, equator: float = 1.0) -> list:
        """The slots of one role: each carrier in order, each followed by its gap.

        ``equator``: probability that the other carrier's ideal state is on the equator (recovery only).
        """
        key = (role, equator)
        if key not in self._roles:
            self._roles[key] = self._role(role, equator)
        return self._roles[key]

    def _role(self, role: str, equator: float) -> list:
        ch, slots = self.channels, []
        gap = ch.fixed(("idle", round(self.gap_ns, 9)), ch.idle(self.gap_ns))
        for c in self.order:
            if c == ch.k:
                slots += [ch.own_slot(self.pauli_set, role, self.tg_ns), gap]
            else:
                p = pulse_probability(self.pauli_set, role, equator)
                key = ("other", c, role, p, round(self.tg_ns, 9))
                if key not in ch.slots():
                    channel, res = ch.other_slot(c, role, p, self.tg_ns)
                    ch.slots()[key] = ch.fixed(None, channel), res
                other, res = ch.slots()[key]
                self.residual = max(self.residual, res)
                slots.append(_product(gap, other))
        return _merged(slots)

    @property
    def spectators(self) -> list[str]:
        return [c for c in self.order if c != self.channels.k]


def _merged(slots: list) -> list:
    """Consecutive fixed channels multiplied into one."""
    out = []
    for s in slots:
        if isinstance(s, Fixed) and out and isinstance(out[-1], Fixed):
            out[-1] = _product(s, out[-1])
        else:
            out.append(s)
    return out


def _run(slots: list, x: np.ndarray, apply) -> np.ndarray:
    for s in slots:
        x = apply(s, x)
    return x


def readout(system: OpenSystem, transmon: str) -> np.ndarray:
    """Functionals (2, 6, n) of pole-tracked member states at a data point's end: the fidelity (population of
    each pole's level, +z: 0, -z: 1) and the leaked population, member-weighted."""
    d, w = system.levels, system.weights[transmon]
    out = np.zeros((2, 6, len(w), d * d))
    for pole, level in ((0, 0), (1, 1)):
        out[0, pole, :, level * (d + 1)] = w
        for i in range(2, d):
            out[1, pole, :, i * (d + 1)] = w
    return out.reshape(2, 6, -1)


def end_functionals(model: CaseModel) -> dict[float, np.ndarray]:
    """Per probability (0 or 1) that the other carrier is on the equator: ``readout`` pulled back through
    the recovery and last Pauli slots, (2, 6, n)."""
    if "ends" not in model._roles:
        ch = model.channels
        out = {}
        for e in (0.0, 1.0):
            f = readout(ch.system, ch.k)
            for slot in reversed(model.role("recovery", e) + model.role("pauli")):
                f = np.stack([pull_back(slot, g) for g in f])
            out[e] = f
        model._roles["ends"] = out
    return model._roles["ends"]


def exact_decay(model: CaseModel, n_max: int) -> dict[str, np.ndarray]:
    """Expected F(N) and leaked population of infinitely many sequences, N = 0 ... n_max (pole tracking,
    the noise members held through each sequence)."""
    ch = model.channels
    x = np.zeros((6, ch.n), dtype=complex)
    x[0] = np.tile(np.eye(ch.d2)[0], ch.m)  # |0><0| in every member
    pauli, half = model.role("pauli"), model.role("pi2")
    ends = end_functionals(model)
    q = pole_chain(model.pauli_set, "pauli", np.eye(6)[0])  # the other carrier's ideal pole
    x = _run(pauli, x, apply_poles)
    out = np.zeros((2, n_max + 1))
    out[:, 0] = np.real(np.einsum("kpi,pi->k", readout(ch.system, ch.k), x))
    for n in range(1, n_max + 1):
        if n > 1:
            x = _run(pauli, _run(half, x, apply_poles), apply_poles)
            q = pole_chain(model.pauli_set, "pauli", pole_chain(model.pauli_set, "pi2", q))
        e = float(q[EQUATOR].sum()) if model.spectators else 1.0
        out[:, n] = np.real(np.einsum("kpi,pi->k", e * ends[1.0] + (1 - e) * ends[0.0], x))
    return {"n_pi2": np.arange(n_max + 1), "fidelity": out[0], "P2": out[1]}


def _collapse(system: OpenSystem, transmon: str) -> tuple[np.ndarray, np.ndarray]:
    """(B, W): broadcast a state to every member (n, d^2) and the weighted member sum (d^2, n)."""
    d2, w = system.levels**2, system.weights[transmon]
    return np.tile(np.eye(d2), (len(w), 1)).astype(complex), np.kron(w[None, :], np.eye(d2)).astype(complex)


def averaged_step(model: CaseModel) -> np.ndarray:
    """The twirl (4 d^2, 4 d^2) of one averaged step (pi/2 slots, then Pauli slots), collapsed over the
    members (they start broadcast and end weighted)."""
    ch = model.channels
    b, w = _collapse(ch.system, ch.k)
    d2 = ch.d2
    x = np.einsum("ab,ij->aibj", np.eye(4), b).reshape(4, ch.n, 4 * d2)
    x = _run(model.role("pi2") + model.role("pauli"), x, apply_twirl)
    return np.matmul(w, x).reshape(4 * d2, 4 * d2)


def leakage_seepage(channel: np.ndarray, levels: int) -> tuple[float, float]:
    """(L1, L2) of a channel (d^2, d^2), computational subspace levels 0, 1 (Wood & Gambetta eqs. 3-4)."""
    d = levels
    p_c = np.diag([1.0, 1.0] + [0.0] * (d - 2))
    p_l = np.eye(d) - p_c
    out = lambda rho: channel @ rho.T.reshape(-1)  # noqa: E731  (column stacking)
    pops = lambda v: np.real(v[:: d + 1])  # noqa: E731
    l1 = pops(out(p_c / 2))[2:].sum()
    l2 = pops(out(p_l / (d - 2)))[:2].sum()
    return float(l1), float(l2)


def _dominant(block: np.ndarray, left: np.ndarray, right: np.ndarray, skip_stationary: bool) -> tuple[complex, float]:
    """(eigenvalue, weight) of the mode of ``block`` with the largest weight in left^T block^N right."""
    lam, vec_r = np.linalg.eig(block)
    vec_l = np.linalg.inv(vec_r)
    weight = np.abs((left @ vec_r) * (vec_l @ right))
    if skip_stationary:
        weight = np.where(np.arange(len(lam)) == np.argmin(np.abs(lam - 1)), 0.0, weight)
    i = int(np.argmax(weight))
    return complex(lam[i]), float(weight[i])


def _pairing(levels: int) -> np.ndarray:
    """w (4, d^2): qubit Liouville index i + 2 j paired with the same element i + d j of d levels."""
    w = np.zeros((4, levels * levels))
    for i in range(2):
        for j in range(2):
            w[i + 2 * j, i + levels * j] = 1.0
    return w


def step_quantities(twirl: np.ndarray, levels: int) -> dict:
    """L1, L2, F_pro, subspace_error, lambda_dep, lambda_leak, alpha, gamma and eps_exact of the averaged
    step's twirl (4 d^2, 4 d^2) (module docstring)."""
    d2 = levels**2
    q = np.kron(PAULI_BASIS, np.eye(d2))  # ideal factor to the Pauli basis
    t = (q.conj().T @ twirl @ q).reshape(4, d2, 4, d2)
    e_bar = t[0, :, 0, :]
    l1, l2 = leakage_seepage(e_bar, levels)
    w = _pairing(levels).reshape(-1)
    f_pro = float(np.real(w @ twirl @ w)) / 4
    left, right = (w @ q).reshape(4, d2), (q.conj().T @ w).reshape(4, d2)
    adjoint = t[1:, :, 1:, :].reshape(3 * d2, 3 * d2)
    lam_dep, _ = _dominant(adjoint, left[1:].reshape(-1), right[1:].reshape(-1), False)
    lam_leak, weight = _dominant(e_bar, left[0], right[0], True)
    if weight < 1e-12:
        lam_leak = complex(1.0 - l1 - l2)
    f_avg = (2 * f_pro + 1 - l1) / 3
    return {"L1": l1, "L2": l2, "F_pro": f_pro, "subspace_error": 1 - f_avg,
            "lambda_dep": abs(lam_dep), "lambda_dep_phase_rad": float(np.angle(lam_dep)),
            "lambda_leak": abs(lam_leak), "alpha_exact": float(-np.log(abs(lam_dep))),
            "gamma_exact": float(-np.log(abs(lam_leak))), "eps_exact": (1 - abs(lam_dep)) / 2}


def asymptote(model: CaseModel, twirl: np.ndarray) -> float:
    """F(N -> infinity) of the averaged channel: in the limit the error state decouples from the ideal pole
    (every mode but the stationary one decays), so each pole p holds pi_p rho_stat, rho_stat the
    stationary state of E_bar reached from |0><0| and pi the stationary pole distribution; then the data point's end, the
    other carrier on the equator with its stationary probability."""
    ch = model.channels
    d2 = ch.d2
    q = np.kron(PAULI_BASIS, np.eye(d2))
    e_bar = (q.conj().T @ twirl @ q)[:d2, :d2]
    lam, vecs = np.linalg.eig(e_bar)
    stat = np.abs(lam - 1) < 1e-9  # the projector onto them, applied to |0><0| (a degenerate limit keeps
    rho = vecs[:, stat] @ (np.linalg.inv(vecs)[stat] @ np.eye(d2)[0])  # what started in the qubit there)
    b, _ = _collapse(ch.system, ch.k)
    pi = stationary_poles(model.pauli_set)
    e = float(pi[EQUATOR].sum()) if model.spectators else 1.0
    ends = end_functionals(model)
    f = e * ends[1.0][0] + (1 - e) * ends[0.0][0]  # (6, n)
    return float(np.real(np.einsum("pi,p,i->", f, pi, b @ rho)))


@lru_cache(maxsize=None)
def _stationary_poles(pauli_set: str) -> tuple[float, ...]:
    q = pole_chain(pauli_set, "pauli", np.eye(6)[0])
    step = pole_transition(pauli_set, "pauli") @ pole_transition(pauli_set, "pi2")
    for _ in range(200):
        q = step @ q
    return tuple(q)


def stationary_poles(pauli_set: str) -> np.ndarray:
    """Long-sequence distribution (6,) of the ideal pole before a data point's recovery."""
    return np.array(_stationary_poles(pauli_set))


def case_quantities(model: CaseModel, n_max: int) -> tuple[dict, dict[str, np.ndarray]]:
    """Exact quantities of one case at one t_b (``step_quantities``, A_predicted, twirl_residual) and its
    exact decay (``exact_decay``)."""
    twirl = averaged_step(model)
    out = step_quantities(twirl, model.channels.system.levels)
    out["A_predicted"] = asymptote(model, twirl)
    decay = exact_decay(model, n_max)
    out["twirl_residual"] = model.residual
    return out, decay


# Columns of the exact-quantities tables, after the case columns of rb_eps.csv.
EXACT_COLUMNS = ["L1", "L2", "subspace_error", "A_predicted", "eps_exact", "alpha_exact", "gamma_exact",
                 "lambda_dep", "lambda_dep_phase_rad", "lambda_leak", "F_pro", "twirl_residual", "n_max"]


def fits_of_exact(points: list[np.ndarray], fidelities: list[np.ndarray]) -> list[dict]:
    """``<model>`` -> eps_of_exact_<model>, A_of_exact_<model> per decay (fidelity at its data points),
    unweighted; decays with the same number of points fitted together (``analysis.rb.fit_decays``)."""
    out = [{} for _ in points]
    sizes = [len(p) for p in points]
    for size in sorted(set(sizes)):
        rows = [i for i, m in enumerate(sizes) if m == size]
        ns, fs = np.array([points[i] for i in rows]), np.array([fidelities[i] for i in rows])
        for name in MODELS:
            for i, fit in zip(rows, fit_decays(ns, fs, name)):
                out[i].update({f"eps_of_exact_{name}": fit["eps"], f"A_of_exact_{name}": fit["A"]})
    return out


def exact_case(channels: Channels, case, target: str, tg_ns: float, tb_ns: float, pauli_set: str,
               rb: dict, fit: bool = True) -> tuple[dict, list[dict]]:
    """Exact quantities (key columns of rb_eps.csv, then ``EXACT_COLUMNS`` and the fits of the exact decay)
    and the exact decay (one row per N) of one case, target and t_b [ns]; ``channels`` of that target.

    The paper's and the stage's models are fitted to the exact decay at the stage's data points
    (unweighted: the infinite-sample mean has no noise), ``<model>`` -> eps, A in ``fits_of_exact``;
    ``fit`` False: without them (the row's ``_points`` and ``_fidelity`` kept for :func:`fits_of_exact`).
    """
    gap = tb_ns if len(case.carriers) == 1 else (tb_ns - tg_ns) / 2
    n_max = n_max_for(1e3 * rb["span_us"], tg_ns, tb_ns)
    out, decay = case_quantities(CaseModel(channels, case.carriers, pauli_set, tg_ns, gap), n_max)
    key = {**case.rows_for(target), "pauli_set": pauli_set, "tg_ns": tg_ns, "tb_ns": tb_ns,
           "ts_ns": 2 * (tg_ns + tb_ns)}
    points = data_points(n_max, rb["data_points"])
    fits = fits_of_exact([points], [decay["fidelity"][points]])[0] if fit else {
        "_points": points, "_fidelity": decay["fidelity"][points]}
    row = {**key, **{k: out[k] for k in EXACT_COLUMNS if k != "n_max"}, "n_max": n_max, **fits}
    decays = [{**key, "n_pi2": int(n), "fidelity_exact": float(f), "P2_exact": float(p)}
              for n, f, p in zip(decay["n_pi2"], decay["fidelity"], decay["P2"])]
    return row, decays


def exact_cases(system: OpenSystem, pulses: dict, table, cases, tg_ns: float, pauli_set: str, rb: dict,
                log=None) -> tuple[list[dict], list[dict]]:
    """:func:`exact_case` of every RB case, target and t_b of one t_g and Pauli set, as the RB stage runs them.

    ``pulses``: ``experiments.rb.pulse_pairs`` of the gate-set ``table``; ``rb``: the config's rb section.
    """
    rows, decays = [], []
    for case in cases:
        comp = compensation(table, case, rb["virtual_z"])
        pairs = {d[0]: pulses[d] for d in case.drives}
        for target in case.carriers:
            channels = Channels(system, target, pairs, comp)
            for tb in map(float, buffers(case.mode, tg_ns, rb)):
                row, decay = exact_case(channels, case, target, tg_ns, tb, pauli_set, rb, fit=False)
                rows.append(row)
                decays += decay
                if log:
                    log(f"{case.mode} {case.drives} target {target} t_b = {tb:g} ns: L1 = {row['L1']:.3g}, "
                        f"L2 = {row['L2']:.3g}, eps_exact = {row['eps_exact']:.4g}, A = {row['A_predicted']:.3f}")
    fits = fits_of_exact([r.pop("_points") for r in rows], [r.pop("_fidelity") for r in rows])
    return [{**r, **f} for r, f in zip(rows, fits)], decays


def leakage_table(exact: pd.DataFrame, fits: pd.DataFrame) -> pd.DataFrame:
    """rb_leakage_rates.csv: per case, t_b and fit model, the exact quantities (``exact_cases``) beside the
    model's fitted alpha, gamma, A, eps (with its interval) from rb_eps.csv and its fit of the exact decay."""
    keys = list(KEY_COLUMNS)
    exact, fits = exact.copy(), fits.copy()
    for frame in (exact, fits):
        for col in ("tg_ns", "tb_ns", "ts_ns"):
            frame[col] = frame[col].astype(float).round(6)
        for col in set(keys) - {"tg_ns", "tb_ns", "ts_ns"}:
            frame[col] = frame[col].astype(str)
    fitted = fits[keys + ["model", "selected", "alpha", "gamma", "A", "eps", "eps_ci_low", "eps_ci_high"]]
    out = exact.merge(fitted, on=keys, how="inner", validate="one_to_many")
    if len(out) != len(fits):
        raise ValueError(f"{len(fits) - len(out)} fitted rows have no exact row (different RB settings?)")
    of_exact = [c for c in exact.columns if c.startswith(("eps_of_exact_", "A_of_exact_"))]
    out["eps_of_exact_decay"] = [r[f"eps_of_exact_{r.model}"] for _, r in out.iterrows()]
    out["A_of_exact_decay"] = [r[f"A_of_exact_{r.model}"] for _, r in out.iterrows()]
    return out.drop(columns=of_exact)[keys + EXACT_COLUMNS + ["model", "selected", "alpha", "gamma", "A", "eps",
                                                               "eps_ci_low", "eps_ci_high", "eps_of_exact_decay",
                                                               "A_of_exact_decay"]]
