"""Open-system engine of the coupled pair: Q_a and Q_b in one d^2-level space, with the bus exchange J.

The product engine (:mod:`wahwah.physics.engine`) evolves each transmon on its own; with the
device's ``extensions.bus_coupling_MHz`` = J/2pi != 0 the transmons exchange excitations
(:func:`wahwah.physics.extensions.bus_exchange`), so here the density matrix of the pair
(d^2 x d^2, Q_a first in the tensor; superoperators (d^4, d^4), column stacking) is propagated whole.

Frame: one common frame rotating at w_ref N, N = n_a + n_b (w_ref: Q_a's carrier). H0 + H_J
conserves N and the dissipators (relaxation, white dephasing of each transmon) commute with the
superoperator of exp(-i phi N), so idles are free evolution under one time-independent Liouvillian
(exact: eigendecomposition once), and a pulse of carrier c started at t0 with drive phase phi is
P(phi + (w_ref - w_c) t0) S_c P^dagger, S_c its phase-0, start-0 superoperator in the common frame,
P the superoperator of exp(i angle N): the product engine's trick with n -> N.

Noise: each transmon's Markovian part as the product engine uses it (T1, T1_21, white dephasing
gamma_phi of its :class:`~wahwah.physics.decoherence.Noise`); the low-frequency (quasi-static or
telegraph) ensembles are left out (one member): compare with the product engine at the same noise
(:func:`markovian`). Units: ns, rad/ns, 1/ns.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy.linalg import expm
from scipy.optimize import linear_sum_assignment

from wahwah.physics.decoherence import Noise, collapse_matrices
from wahwah.physics.device import TRANSMONS, TWO_PI, Device
from wahwah.physics.engine import OpenSystem, open_system
from wahwah.physics.extensions import coupled_pair
from wahwah.physics.pulses import Shape
from wahwah.physics.superop import OpenTransmon, liouvillian, pulse_superop


def markovian(noise: Noise) -> Noise:
    """``noise`` without its low-frequency part (sigma = 0, no correlation time): T1s and white dephasing."""
    return replace(noise, sigma=0.0, tau_c_ns=None)


def markovian_system(system: OpenSystem) -> OpenSystem:
    """The product engine's system of the same device and numerics at the pair engine's noise (Markovian only)."""
    return open_system(system.device, system.levels, system.dt_ns, 1.0, 1.0,
                       noise={k: markovian(system.noise[k]) for k in TRANSMONS})


def pair_number(levels: int) -> np.ndarray:
    """Diagonal of N = n_a + n_b on the pair (d^2,), Q_a first."""
    n = np.arange(levels)
    return np.add.outer(n, n).ravel().astype(float)


def pair_phase_exponents(levels: int) -> np.ndarray:
    """N_i - N_j at the column-stacked index i + d^2 j (d^4,): exp(i angle (N_i - N_j)) is Ad exp(i angle N)."""
    n = pair_number(levels)
    return (n[:, None] - n[None, :]).T.reshape(-1)


def pair_collapse(noise: dict[str, Noise], levels: int) -> list[np.ndarray]:
    """Collapse operators (d^2 x d^2) of both transmons' Markovian noise (each on its own factor)."""
    eye = np.eye(levels)
    return ([np.kron(c, eye) for c in collapse_matrices(markovian(noise["qa"]), levels)]
            + [np.kron(eye, c) for c in collapse_matrices(markovian(noise["qb"]), levels)])


@dataclass(frozen=True)
class PairGate:
    """A pulse of ``carrier`` on the pair: superoperator (d^4, d^4) in the common frame, phase 0, start 0.

    offset: w_ref - w_c (rad/ns), the rate at which a start time turns into a drive phase.
    """

    carrier: str
    tg_ns: float
    superop: np.ndarray
    offset: float


@dataclass
class PairSystem:
    """The coupled pair of ``device`` with Markovian ``noise`` per transmon; ``dt_ns``: Magnus step of pulses."""

    device: Device
    levels: int
    dt_ns: float
    noise: dict[str, Noise]
    _memo: dict = field(default_factory=dict, repr=False)

    @property
    def w_ref(self) -> float:
        """The common frame's rate per excitation (rad/ns): Q_a's carrier."""
        return TWO_PI * self.device.carrier_GHz("qa")

    def offset(self, carrier: str) -> float:
        """w_ref - w_c (rad/ns)."""
        return self.w_ref - TWO_PI * self.device.carrier_GHz(carrier)

    def operators(self, carrier: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(H0 + H_J, Hx, Hy) (d^2 x d^2) in ``carrier``'s frame (:func:`coupled_pair`)."""
        return coupled_pair(self.device, carrier, self.levels)

    def h0_ref(self) -> np.ndarray:
        """H0 + H_J in the common frame: the carrier-frame one plus (w_c - w_ref) N."""
        h0 = self.operators("qa")[0]
        return h0 + np.diag(-self.offset("qa") * pair_number(self.levels))

    def liouvillian(self, h: np.ndarray) -> np.ndarray:
        return liouvillian(h, pair_collapse(self.noise, self.levels))

    def gate(self, shape: Shape, amplitude: float, carrier: str) -> PairGate:
        """The pulse ``shape`` (amplitude rad/ns) of ``carrier`` on the pair (fourth-order Magnus at ``dt_ns``).

        Integrated in the carrier frame, where the drive is the envelope, then taken to the common frame:
        S = Ad V(t_g) S_c with V(t) = exp(i (w_ref - w_c) N t) (as :func:`superop.to_own_frame`)."""
        h0, hx, hy = self.operators(carrier)
        ot = OpenTransmon(self.liouvillian(h0)[None], liouvillian(hx), liouvillian(hy))
        s_c = pulse_superop(ot, shape, amplitude, self.dt_ns)[0]
        off = self.offset(carrier)
        p = np.exp(1j * off * shape.tg_ns * pair_phase_exponents(self.levels))
        return PairGate(carrier, shape.tg_ns, p[:, None] * s_c, off)

    def idle(self, duration_ns: float) -> np.ndarray:
        """exp(L0 t) (d^4, d^4) in the common frame, exact (eigendecomposition of L0 once; expm if ill-conditioned)."""
        if "eig" not in self._memo:
            l0 = self.liouvillian(self.h0_ref())
            w, v = np.linalg.eig(l0)
            self._memo["eig"] = (l0, w, v, np.linalg.inv(v) if np.linalg.cond(v) < 1e6 else None)
        key = ("idle", float(duration_ns))
        if key not in self._memo:
            l0, w, v, vinv = self._memo["eig"]
            self._memo[key] = expm(l0 * duration_ns) if vinv is None else (v * np.exp(w * duration_ns)) @ vinv
        return self._memo[key]


    def readout_weights(self) -> np.ndarray:
        """W (d^2, d^4) with populations p = Re(W vec(rho)) in the dressed basis of H0 + H_J (the readout's).

        The dispersive readout is slow against 1/delta, so it identifies the dressed eigenstates: with J,
        the eigenstate of |1a1b> holds 2 J^2 / delta^2 of |0a2b>, which is not leakage. Each bare label
        takes the eigenvector of largest overlap (a one-to-one assignment); at J = 0 W reads the diagonal."""
        if "readout" not in self._memo:
            _, v = np.linalg.eigh(self.h0_ref())
            rows, cols = linear_sum_assignment(-np.abs(v) ** 2)
            v = v[:, cols[np.argsort(rows)]]  # column i: the dressed state of bare label i
            d2 = len(v)
            # p_k = sum_ij conj(v_ik) v_jk rho_ij, rho_ij at column-stacked index i + d2 j
            self._memo["readout"] = np.einsum("ik,jk->kji", v.conj(), v).reshape(d2, d2 * d2)
        return self._memo["readout"]


def pair_system(system: OpenSystem) -> PairSystem:
    """The pair engine of the product engine's ``system``: its device (with J), levels, Magnus step, Markovian noise."""
    return PairSystem(system.device, system.levels, system.dt_ns, {k: markovian(system.noise[k]) for k in TRANSMONS})


def with_pair_phase(s: np.ndarray, levels: int, angle_rad) -> np.ndarray:
    """P S P^dagger, P = Ad exp(i angle N): the pulse with drive phase ``angle`` (broadcasts over angles)."""
    p = np.exp(1j * np.multiply.outer(np.asarray(angle_rad, float), pair_phase_exponents(levels)))
    return p[..., :, None] * s * p[..., None, :].conj()


class PairBatch:
    """The pair through n sequences of equal timing at once: states (n, d^4) in the common frame.

    The interface of :class:`wahwah.physics.engine.Batch` (pulses with a drive phase per sequence,
    ``active`` False: idle instead), and the marginal populations of each transmon.
    """

    def __init__(self, system: PairSystem, n: int):
        d2 = system.levels**2
        rho = np.zeros((d2, d2), dtype=complex)
        rho[0, 0] = 1.0
        self.system, self.t = system, 0.0
        self.v = np.broadcast_to(rho.T.reshape(-1), (n, d2 * d2)).copy()
        self._exponents = pair_phase_exponents(system.levels)

    def copy(self) -> "PairBatch":
        out = object.__new__(PairBatch)
        out.__dict__.update(self.__dict__)
        out.v = self.v.copy()
        return out

    def idle(self, duration_ns: float) -> "PairBatch":
        if duration_ns > 0:
            self.v = self.v @ self.system.idle(duration_ns).T
            self.t += duration_ns
        return self

    def pulse(self, gate: PairGate, phase_rad: np.ndarray, active: np.ndarray | None = None) -> "PairBatch":
        """``gate`` with drive phase ``phase_rad`` (n,) starting now; where ``active`` is False, idle instead."""
        if active is not None and not np.any(active):
            return self.idle(gate.tg_ns)
        angle = np.broadcast_to(np.asarray(phase_rad, float), (len(self.v),)) + gate.offset * self.t
        p = np.exp(1j * np.multiply.outer(angle, self._exponents))
        out = p * ((p.conj() * self.v) @ gate.superop.T)
        if active is not None and not np.all(active):
            still = ~np.asarray(active)
            out[still] = self.v[still] @ self.system.idle(gate.tg_ns).T
        self.v = out
        self.t += gate.tg_ns
        return self

    def populations(self) -> dict[str, np.ndarray]:
        """Marginal level populations of each transmon in the dressed (readout) basis: {qa, qb} -> (n, d)."""
        d = self.system.levels
        p = np.real(self.v @ self.system.readout_weights().T).reshape(-1, d, d)
        return {"qa": p.sum(axis=2), "qb": p.sum(axis=1)}
