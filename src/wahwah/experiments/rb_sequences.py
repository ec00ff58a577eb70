"""Randomized-benchmarking sequences as the supplement draws them ("Pulse randomization").

Per transmon: ``trains`` pseudo-random trains of pi/2 pulses H_1 ... H_Nmax about +-x, +-y
(equal probabilities), each interleaved with ``randomisations`` trains of Nmax + 1 Pauli
pulses P_0 ... P_Nmax, so trains x randomisations sequences. The data point at N is the
sequence truncated after N pi/2 pulses, the last of them replaced by the recovery R_N that
takes the ideal state to a pole (identity if it is there already):

    N = 0:  P_0;    N >= 1:  P_0 H_1 P_1 ... H_{N-1} P_{N-1} R_N P_N.

Pauli sets: ``experiment`` {I, +-X_pi, +-Y_pi}, 1/5 each (what was run); ``corrected`` I 1/4
and +-X_pi, +-Y_pi, +-Z_pi 1/8 each, Z a virtual gate. Gate codes: 0 identity (an idle of
t_g), 1 a pulse of drive phase ``phase`` (x: 0, y: pi/2, negative sign: + pi), 2 a virtual
Z of angle ``phase`` (+-pi). The ideal state is tracked with the model's own phase
convention (a pulse of phase phi is D(phi) Rx(theta) D(phi)^dagger, D = diag(1, e^{i phi}),
a virtual Z of angle a is D(a)), so ideal gates reproduce it exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.control.gates import rx

IDENTITY, PULSE, VIRTUAL_Z = 0, 1, 2
AXIS_PHASE = {"x": 0.0, "y": np.pi / 2}
# (gate code, axis, sign, probability)
PAULI_SETS = {
    "experiment": [(IDENTITY, "-", 0, 1 / 5), (PULSE, "x", 1, 1 / 5), (PULSE, "x", -1, 1 / 5),
                   (PULSE, "y", 1, 1 / 5), (PULSE, "y", -1, 1 / 5)],
    "corrected": [(IDENTITY, "-", 0, 1 / 4), (PULSE, "x", 1, 1 / 8), (PULSE, "x", -1, 1 / 8),
                  (PULSE, "y", 1, 1 / 8), (PULSE, "y", -1, 1 / 8), (VIRTUAL_Z, "z", 1, 1 / 8),
                  (VIRTUAL_Z, "z", -1, 1 / 8)],
}
HALF_CHOICES = [(PULSE, "x", 1), (PULSE, "x", -1), (PULSE, "y", 1), (PULSE, "y", -1)]


def phase_of(code: int, axis: str, sign: int) -> float:
    """Drive phase (rad) of a pulse about ``axis`` with ``sign``; the angle of a virtual Z."""
    if code == VIRTUAL_Z:
        return sign * np.pi
    if code == IDENTITY:
        return 0.0
    return AXIS_PHASE[axis] + (np.pi if sign < 0 else 0.0)


def ideal_gate(code: int, phase: float, theta: float) -> np.ndarray:
    """The qubit unitary (2, 2) of a gate in the model's phase convention."""
    d = np.diag([1.0, np.exp(1j * phase)])
    if code == IDENTITY:
        return np.eye(2, dtype=complex)
    if code == VIRTUAL_Z:
        return d
    return d @ rx(theta) @ d.conj().T


@dataclass(frozen=True)
class Sequences:
    """Gate codes and phases (rad) of S sequences of one transmon, N = 0 ... n_max.

    pauli_*[s, k]: P_k; half_*[s, k]: H_k (k >= 1; column 0 unused); recovery_*[s, k]: R_k;
    ideal_level[s, k]: the level (0 or 1) the data point at N = k ideally ends in.
    """

    transmon: str
    pauli_set: str
    pauli_code: np.ndarray
    pauli_phase: np.ndarray
    half_code: np.ndarray
    half_phase: np.ndarray
    recovery_code: np.ndarray
    recovery_phase: np.ndarray
    ideal_level: np.ndarray
    train: np.ndarray
    randomisation: np.ndarray

    @property
    def n_sequences(self) -> int:
        return self.pauli_code.shape[0]

    @property
    def n_max(self) -> int:
        return self.pauli_code.shape[1] - 1

    def truncated(self, n_max: int) -> "Sequences":
        """The same sequences up to N = n_max (a longer step time fits fewer steps in the span)."""
        cut = {k: v[:, : n_max + 1] for k, v in self.__dict__.items() if isinstance(v, np.ndarray) and v.ndim == 2}
        return Sequences(**{**self.__dict__, **cut})

    def subset_index(self, count: int) -> np.ndarray:
        """The indices of :meth:`subset`'s sequences."""
        return np.unique(np.linspace(0, self.n_sequences - 1, min(count, self.n_sequences)).round().astype(int))

    def subset(self, count: int) -> "Sequences":
        """``count`` of the sequences, evenly spread over the list (so over the trains)."""
        index = self.subset_index(count)
        return Sequences(**{**self.__dict__, **{k: v[index] for k, v in self.__dict__.items()
                                                if isinstance(v, np.ndarray)}})


# The ideal state is always one of six poles (Clifford gates map poles to poles): +z (level 0), -z
# (level 1), +x, -x, +y, -y, as qubit kets.
_H = 1 / np.sqrt(2)
_POLES = np.array([[1, 0], [0, 1], [_H, _H], [_H, -_H], [_H, 1j * _H], [_H, -1j * _H]], dtype=complex)


def _pole_table(gates: list[tuple[int, float]], theta: float) -> np.ndarray:
    """Image pole (G, 6) of each pole under each gate (code, phase) of angle ``theta``."""
    out = np.zeros((len(gates), 6), dtype=int)
    for g, (code, phase) in enumerate(gates):
        overlap = np.abs(_POLES.conj() @ (ideal_gate(code, phase, theta) @ _POLES.T)) ** 2
        out[g] = overlap.argmax(axis=0)
    return out


def _draw(rng: np.random.Generator, choices: list, size) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(choice index, gate codes, phases) drawn from ``choices`` (with probabilities as 4th entries, else
    uniform)."""
    probs = np.array([c[3] for c in choices]) if len(choices[0]) == 4 else None
    idx = rng.choice(len(choices), size=size, p=probs)
    return idx, np.array([c[0] for c in choices])[idx], np.array([phase_of(*c[:3]) for c in choices])[idx]


def draw_sequences(transmon: str, pauli_set: str, n_max: int, trains: int, randomisations: int,
                   seed: int) -> Sequences:
    """Sequences of ``transmon`` (trains x randomisations of them), reproducible from ``seed``.

    The ideal state is tracked as a pole (tables of each gate's pole map), all sequences at once; the
    recovery's random choice between the two pi/2 pulses that reach a pole is drawn in sequence order
    (sequence by sequence, N by N), one draw per data point whose state lies on the equator.
    """
    rng = np.random.default_rng(seed)
    h_idx, h_code, h_phase = _draw(rng, HALF_CHOICES, (trains, n_max + 1))
    p_choices = PAULI_SETS[pauli_set]
    p_idx, p_code, p_phase = _draw(rng, p_choices, (trains * randomisations, n_max + 1))
    train = np.repeat(np.arange(trains), randomisations)
    h_idx, h_code, h_phase = h_idx[train], h_code[train], h_phase[train]
    n = len(train)
    half_options = [(c, phase_of(c, a, s)) for c, a, s in HALF_CHOICES]
    half_map = _pole_table(half_options, np.pi / 2)
    pauli_map = _pole_table([(c[0], phase_of(*c[:3])) for c in p_choices], np.pi)
    pole = np.zeros((n, n_max + 1), dtype=int)  # the state after the prefix of the data point at N
    for k in range(n_max):
        now = pole[:, k] if k == 0 else half_map[h_idx[:, k], pole[:, k]]
        pole[:, k + 1] = pauli_map[p_idx[:, k], now]
    # recovery: identity at a pole; on the equator one of the two pi/2 pulses that reach a pole
    reaching = [[o for o in range(4) if half_map[o, q] < 2] for q in range(6)]
    equator = pole >= 2
    equator[:, 0] = False
    where = np.nonzero(equator)  # row-major: sequence by sequence, N by N, as drawn one at a time
    pick = np.array([rng.integers(2) for _ in range(len(where[0]))], dtype=int)
    option = np.full((n, n_max + 1), -1)
    option[where] = np.array([reaching[q][c] for q, c in zip(pole[where], pick)], dtype=int)
    r_code = np.where(option >= 0, np.array([o[0] for o in half_options])[option], IDENTITY)
    r_phase = np.where(option >= 0, np.array([o[1] for o in half_options])[option], 0.0)
    end = np.where(option >= 0, half_map[np.maximum(option, 0), pole], pole)
    level = (pauli_map[p_idx, end] == 1).astype(int)
    return Sequences(transmon, pauli_set, p_code, p_phase, h_code, h_phase, r_code.astype(int), r_phase, level,
                     train, np.tile(np.arange(randomisations), trains))


def n_max_for(span_ns: float, tg_ns: float, tb_ns: float) -> int:
    """Largest N whose sequence (2N + 1 pulses, each followed by t_b) fits in ``span_ns``."""
    return int((span_ns / (tg_ns + tb_ns) - 1) // 2)


def _axis_sign(code: np.ndarray, phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    axis = np.where(code == VIRTUAL_Z, "z", np.where(code == IDENTITY, "-",
                    np.where(np.isclose(np.mod(phase, np.pi), np.pi / 2), "y", "x")))
    negative = np.where(code == VIRTUAL_Z, phase < 0, np.mod(phase, 2 * np.pi) >= np.pi - 1e-9)
    sign = np.where(code == IDENTITY, 0, np.where(negative, -1, 1))
    return axis, sign


def sequences_frame(seqs: Sequences) -> pd.DataFrame:
    """Tidy table: transmon, pauli_set, sequence, train, randomisation, position, role, gate, axis, sign.

    role: ``pauli`` (P_k), ``pi2`` (H_k) or ``recovery`` (R_k, used only by the data point at k).
    """
    frames = []
    n, k = np.meshgrid(np.arange(seqs.n_sequences), np.arange(seqs.n_max + 1), indexing="ij")
    for role, code, phase, theta, first in (("pauli", seqs.pauli_code, seqs.pauli_phase, "pi", 0),
                                             ("pi2", seqs.half_code, seqs.half_phase, "pi/2", 1),
                                             ("recovery", seqs.recovery_code, seqs.recovery_phase, "pi/2", 1)):
        axis, sign = _axis_sign(code, phase)
        gate = np.where(code == IDENTITY, "I", np.where(code == VIRTUAL_Z, "z_pi", theta))
        sel = k >= first
        frames.append(pd.DataFrame({"transmon": seqs.transmon, "pauli_set": seqs.pauli_set,
                                    "sequence": n[sel], "train": seqs.train[n[sel]],
                                    "randomisation": seqs.randomisation[n[sel]], "position": k[sel],
                                    "role": role, "gate": gate[sel], "axis": axis[sel], "sign": sign[sel]}))
    order = {"pauli": 1, "pi2": 0, "recovery": 2}
    out = pd.concat(frames, ignore_index=True)
    return out.sort_values(["sequence", "position", "role"], key=lambda c: c.map(order) if c.name == "role" else c,
                           ignore_index=True)


def seed_for(seed: int, transmon: str, pauli_set: str) -> int:
    """An independent seed per transmon and Pauli set, derived from the config's seed."""
    keys = [seed, ("qa", "qb").index(transmon), list(PAULI_SETS).index(pauli_set)]
    return int(np.random.SeedSequence(keys).generate_state(1)[0])


ARRAYS = ("pauli_code", "pauli_phase", "half_code", "half_phase", "recovery_code", "recovery_phase",
          "ideal_level", "train", "randomisation")


def to_arrays(seqs: Sequences) -> dict[str, np.ndarray]:
    """The arrays of ``seqs`` under '<transmon>/<name>' keys (for an .npz)."""
    return {f"{seqs.transmon}/{k}": getattr(seqs, k) for k in ARRAYS}


def from_arrays(arrays: dict, transmon: str, pauli_set: str) -> Sequences:
    """Inverse of :func:`to_arrays`."""
    return Sequences(transmon, pauli_set, **{k: np.asarray(arrays[f"{transmon}/{k}"]) for k in ARRAYS})
