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


def _draw(rng: np.random.Generator, choices: list, size) -> tuple[np.ndarray, np.ndarray]:
    """(gate codes, phases) drawn from ``choices`` (with probabilities as 4th entries, else uniform)."""
    probs = np.array([c[3] for c in choices]) if len(choices[0]) == 4 else None
    idx = rng.choice(len(choices), size=size, p=probs)
    return np.array([c[0] for c in choices])[idx], np.array([phase_of(*c[:3]) for c in choices])[idx]


def draw_sequences(transmon: str, pauli_set: str, n_max: int, trains: int, randomisations: int,
                   seed: int) -> Sequences:
    """Sequences of ``transmon`` (trains x randomisations of them), reproducible from ``seed``."""
    rng = np.random.default_rng(seed)
    h_code, h_phase = _draw(rng, HALF_CHOICES, (trains, n_max + 1))
    p_code, p_phase = _draw(rng, PAULI_SETS[pauli_set], (trains * randomisations, n_max + 1))
    train = np.repeat(np.arange(trains), randomisations)
    h_code, h_phase = h_code[train], h_phase[train]
    n = len(train)
    r_code = np.zeros((n, n_max + 1), dtype=int)
    r_phase = np.zeros((n, n_max + 1))
    level = np.zeros((n, n_max + 1), dtype=int)
    half_options = [(c, phase_of(c, a, s)) for c, a, s in HALF_CHOICES]
    for s in range(n):
        psi = np.array([1.0, 0.0], dtype=complex)  # after the prefix of the data point at N
        for k in range(n_max + 1):
            if k > 0:
                if abs(abs(psi[0]) ** 2 - 0.5) > 0.25:
                    r_code[s, k] = IDENTITY
                else:
                    poles = [(c, ph) for c, ph in half_options
                             if abs(abs((ideal_gate(c, ph, np.pi / 2) @ psi)[0]) ** 2 - 0.5) > 0.25]
                    r_code[s, k], r_phase[s, k] = poles[rng.integers(len(poles))]
            end = ideal_gate(r_code[s, k], r_phase[s, k], np.pi / 2) @ psi if k > 0 else psi
            end = ideal_gate(p_code[s, k], p_phase[s, k], np.pi) @ end
            level[s, k] = int(abs(end[1]) ** 2 > 0.5)
            if k > 0:
                psi = ideal_gate(h_code[s, k], h_phase[s, k], np.pi / 2) @ psi
            psi = ideal_gate(p_code[s, k], p_phase[s, k], np.pi) @ psi
    return Sequences(transmon, pauli_set, p_code, p_phase, h_code, h_phase, r_code, r_phase, level,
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
