"""Liouville-space propagators (superoperators) of one open transmon and their frame conjugations.

Density matrices are vectorised by stacking columns (QuTiP's convention): index
i + d*j holds rho_ij, so a superoperator S maps vec(rho) -> vec(E(rho)). A pulse is
integrated with the same fourth-order commutator-free Magnus scheme as the unitaries
(``propagate``), the Liouvillian L(t) = L0 + Omega_I Lx + Omega_Q Ly exponentiated with
scipy's expm on stacks; ensemble members (quasi-static detunings) are a leading axis.
Its accuracy is set by ``dt_ns`` from the convergence test against ``reference_superop``
(QuTiP with tight ODE tolerances). Time in ns, rates in 1/ns, energies in rad/ns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from wahwah.physics.decoherence import Noise, collapse_matrices, collapse_operators
from wahwah.physics.awg import on_line, tail_ns
from wahwah.physics.model import DrivenTransmon, number_operator
from wahwah.physics.propagate import _A1, _A2, _NODES, chain, n_steps
from wahwah.physics.pulses import Shape, rotate


@dataclass(frozen=True)
class OpenTransmon:
    """Liouvillian pieces of one transmon under one carrier (d^2 x d^2 matrices, 1/ns).

    l0[m]: free evolution, dissipators and the detuning of ensemble member m (M, D, D);
    lx, ly: the terms that multiply Omega_I and Omega_Q.
    """

    l0: np.ndarray
    lx: np.ndarray
    ly: np.ndarray
    line: object = None  # the drive line (DrivenTransmon.line)

    @property
    def levels(self) -> int:
        return int(round(np.sqrt(self.lx.shape[-1])))


def open_transmon(op: DrivenTransmon, noise: Noise, detunings: np.ndarray) -> OpenTransmon:
    """Liouvillian pieces of ``op`` with ``noise``; member m adds detunings[m] * n to H (numpy, QuTiP's
    column-stacking convention: tested against ``qutip.liouvillian``)."""
    d = op.levels
    c_ops = collapse_matrices(noise, d)
    n = np.diag(number_operator(d)).astype(complex)
    l0 = np.array([liouvillian(op.h0 + float(dw) * n, c_ops) for dw in detunings])
    return OpenTransmon(l0, liouvillian(op.hx), liouvillian(op.hy), op.line)


def liouvillian(h: np.ndarray, c_ops: list[np.ndarray] = ()) -> np.ndarray:
    """L (d^2, d^2) of drho/dt = -i[H, rho] + sum_c D[c] rho on column-stacked vec(rho): vec(A rho B) = (B^T kron A) vec(rho)."""
    eye = np.eye(h.shape[0])
    out = -1j * (np.kron(eye, h) - np.kron(h.T, eye))
    for c in c_ops:
        cdc = c.conj().T @ c
        out = out + np.kron(c.conj(), c) - 0.5 * np.kron(eye, cdc) - 0.5 * np.kron(cdc.T, eye)
    return out


def pulse_superop(ot: OpenTransmon, shape: Shape, amplitude: float, dt_ns: float) -> np.ndarray:
    """Superoperator of a phase-0 pulse for every member (M, D, D), in the carrier frame (through ``ot.line``: over
    t_g and the line's tail, then each member's free evolution over the tail undone, as :func:`pulse_propagator`).

    Computed in :func:`hermitian_basis`, where every Liouvillian is real (real expm: 2.5x cheaper);
    the same superoperator to rounding (~1e-13).
    """
    tg = shape.tg_ns
    if ot.line is not None:  # the steps of [0, t_g], continued over the line's tail
        dt_ns = tg / n_steps(tg, dt_ns)
        shape = on_line(shape, ot.line, dt_ns)
    n = n_steps(shape.tg_ns, dt_ns)
    h = shape.tg_ns / n
    starts = np.arange(n) * h
    u = hermitian_basis(ot.levels)
    l0, lx, ly = (np.real(u.conj().T @ x @ u) for x in (ot.l0, ot.lx, ot.ly))
    gens = []
    for node in _NODES:
        omega_i, omega_q = amplitude * np.array(shape.unit_envelopes(starts + node * h))
        drive = omega_i[:, None, None] * lx + omega_q[:, None, None] * ly  # (n, D, D)
        gens.append(l0[:, None] + drive[None])  # (M, n, D, D)
    first = expm(h * (_A2 * gens[0] + _A1 * gens[1]))
    second = expm(h * (_A1 * gens[0] + _A2 * gens[1]))
    out = u @ chain(np.moveaxis(second @ first, 1, 0)) @ u.conj().T
    return out if ot.line is None else expm(-tail_ns(ot.line, tg, dt_ns) * ot.l0) @ out  # the tail's free decay undone


def hermitian_basis(levels: int) -> np.ndarray:
    """Unitary U (d^2, d^2) whose columns are vec of an orthonormal basis of Hermitian d x d matrices
    (|i><i|, (|i><j| + |j><i|)/sqrt2, i(|j><i| - |i><j|)/sqrt2): U^dagger S U is real for every
    Hermiticity-preserving superoperator S."""
    d, s = levels, 1 / np.sqrt(2)
    cols = []
    for i in range(d):
        for j in range(i, d):
            m = np.zeros((d, d), dtype=complex)
            if i == j:
                m[i, i] = 1.0
                cols.append(vec(m))
                continue
            m[i, j] = m[j, i] = s
            cols.append(vec(m))
            m = np.zeros((d, d), dtype=complex)
            m[i, j], m[j, i] = -1j * s, 1j * s
            cols.append(vec(m))
    return np.array(cols).T


def idle_superop(l0: np.ndarray, duration_ns: float) -> np.ndarray:
    """exp(L0 t): exact free evolution of every member (M, D, D)."""
    return expm(duration_ns * l0)


def frame_phases(levels: int, angle_rad) -> np.ndarray:
    """Diagonal of the superoperator rho -> D rho D^dagger, D = exp(i angle n) (..., d^2).

    Column stacking: entry i + d*j is exp(i angle (n_i - n_j)).
    """
    return np.exp(1j * np.multiply.outer(np.asarray(angle_rad, dtype=float), frame_phase_exponents(levels)))


def frame_phase_exponents(levels: int) -> np.ndarray:
    """n_i - n_j at the column-stacked index i + d*j (d^2,): the exponent of ``frame_phases`` per angle."""
    n = number_operator(levels)
    return (n[:, None] - n[None, :]).T.reshape(-1)


def with_phase(s: np.ndarray, angle_rad) -> np.ndarray:
    """P S P^dagger with P = frame_phases(angle): the pulse with drive phase ``angle``.

    Also a start-time offset against another carrier (angle = (w_k - w_c) t0) and a
    virtual Z. Dissipators and detunings commute with n, so the cached S serves all.
    ``angle_rad`` broadcasts against the leading axes of ``s``.
    """
    p = frame_phases(int(round(np.sqrt(s.shape[-1]))), angle_rad)
    return p[..., :, None] * s * p[..., None, :].conj()


def to_own_frame(s_carrier: np.ndarray, offset_rad_ns: float, tg_ns: float) -> np.ndarray:
    """A pulse's superoperator in its transmon's own frame, from its carrier frame.

    rho_own(t) = V(t) rho_c(t) V(t)^dagger with V(t) = exp(i (w_k - w_c) n t), equal at
    t = 0; hence S_own = Ad V(tg) S_c. ``offset_rad_ns`` is w_k - w_c.
    """
    p = frame_phases(int(round(np.sqrt(s_carrier.shape[-1]))), offset_rad_ns * tg_ns)
    return p[:, None] * s_carrier


def vec(rho: np.ndarray) -> np.ndarray:
    """Column-stacked vector of a density matrix (..., d, d) -> (..., d^2)."""
    return np.swapaxes(rho, -1, -2).reshape(rho.shape[:-2] + (-1,))


def unvec(v: np.ndarray) -> np.ndarray:
    """Inverse of :func:`vec`."""
    d = int(round(np.sqrt(v.shape[-1])))
    return np.swapaxes(v.reshape(v.shape[:-1] + (d, d)), -1, -2)


def reference_superop(op: DrivenTransmon, noise: Noise, detuning: float, drive, tg_ns: float,
                      atol: float = 1e-12, rtol: float = 1e-11, t0_ns: float = 0.0) -> np.ndarray:
    """Slow direct integration from t0 to t0 + tg with QuTiP (adaptive ODE, tight tolerances), (D, D).

    ``drive(t) -> (Omega_I, Omega_Q)`` in rad/ns, so explicit carrier terms can be tested.
    """
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it
    n = qutip.Qobj(np.diag(number_operator(op.levels)))

    def coeff(which):
        return lambda t: float(drive(t)[which])

    ham = qutip.QobjEvo([qutip.Qobj(op.h0) + detuning * n, [qutip.Qobj(op.hx), coeff(0)],
                         [qutip.Qobj(op.hy), coeff(1)]])
    opts = {"atol": atol, "rtol": rtol, "max_step": tg_ns / 400, "nsteps": 10**7}
    props = qutip.propagator(ham, [t0_ns, t0_ns + tg_ns], c_ops=collapse_operators(noise, op.levels), options=opts)
    return props[-1].full()


def shape_drive(shape: Shape, amplitude: float, phase_rad: float = 0.0, offset_rad_ns: float = 0.0,
                t0_ns: float = 0.0):
    """(Omega_I, Omega_Q)(t) of a pulse started at t0, seen from a frame offset w_k - w_c.

    The complex drive (I + iQ)(t - t0) exp(i (phase + offset t)) (config/README.md, frames).
    """

    def drive(t):
        i, q = shape.unit_envelopes(np.array([t - t0_ns]))
        i, q = rotate(amplitude * i, amplitude * q, phase_rad + offset_rad_ns * t)
        return i[0], q[0]

    return drive
