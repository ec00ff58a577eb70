"""Pulses beyond the rotating-wave approximation: the real field of the drive line on every transition.

The line carries V(t) = Re[Omega(t) exp(-i w_c (t0 + t))], Omega = Omega_I + i Omega_Q (rad/ns), and transmon k sees
    H_lab(t) = sum_l E_l |l><l| + V(t) sum_l lambda_l (|l><l-1| + h.c.)
(E_l the lab-frame level energies). In the frame R(t) = exp(i w_c (t0 + t) n) of the project's propagators
this is exactly the RWA Hamiltonian of :mod:`wahwah.physics.model` with Omega replaced by
    Omega_full(t) = Omega(t) + conj(Omega(t)) exp(2i (w_c t + chi)),   chi = w_c t0,
the second term being the counter-rotating one. Both forms are integrated here with the same fourth-order
commutator-free Magnus scheme as the RWA propagators (:func:`wahwah.physics.propagate.pulse_propagators`), on
ps steps; the lab-frame propagator is transformed back, U = D(chi) exp(i w_c T n) U_lab D(chi)^dagger,
D(chi) = exp(i chi n). Its second-order effect is the Bloch-Siegert shift of each level (:func:`bloch_siegert_coefficients`).
Time in ns, frequencies in rad/ns.
"""

from __future__ import annotations

import numpy as np

from wahwah.physics.model import DrivenTransmon
from wahwah.physics.propagate import idle, node_times, pulse_propagators
from wahwah.physics.pulses import rotate


def full_quadratures(omega_i: np.ndarray, omega_q: np.ndarray, t_ns: np.ndarray, carrier_rad_ns: float,
                     carrier_phase_rad) -> tuple[np.ndarray, np.ndarray]:
    """(I, Q) of Omega + conj(Omega) exp(2i (w_c t + chi)) at times t: co- plus counter-rotating parts.

    ``carrier_phase_rad`` (chi) may be an array: the result then has its shape in front, (..., len(t)).
    """
    chi = np.asarray(carrier_phase_rad, float)[..., None]
    rot = np.exp(2j * (carrier_rad_ns * np.asarray(t_ns) + chi))
    omega = omega_i + 1j * omega_q
    full = omega + np.conj(omega) * rot
    return full.real, full.imag


def line_field(omega_i: np.ndarray, omega_q: np.ndarray, t_ns: np.ndarray, carrier_rad_ns: float,
               carrier_phase_rad) -> np.ndarray:
    """V(t) = Re[Omega exp(-i (w_c t + chi))] = Omega_I cos + Omega_Q sin (rad/ns), shape (..., len(t))."""
    chi = np.asarray(carrier_phase_rad, float)[..., None]
    return np.real((omega_i + 1j * omega_q) * np.exp(-1j * (carrier_rad_ns * np.asarray(t_ns) + chi)))


def lab_operator(op: DrivenTransmon, carrier_rad_ns: float) -> DrivenTransmon:
    """The lab-frame transmon: energies E_l = h0_l + l w_c; hx (times 2 V(t)) is the charge-like coupling."""
    n = np.arange(op.levels)
    return DrivenTransmon(op.h0 + np.diag(n * carrier_rad_ns), op.hx, np.zeros_like(op.hy))


def full_propagators(op: DrivenTransmon, shape, amplitude: float, carrier_rad_ns: float, dt_ns: float,
                     carrier_phases_rad=(0.0,), phase_rad: float = 0.0, frame: str = "rotating") -> np.ndarray:
    """Propagators (B, d, d) of a pulse without the RWA, in the carrier frame of ``op``, one per carrier phase chi.

    ``op`` is the RWA operator set (:func:`wahwah.physics.model.driven_transmon`), ``carrier_rad_ns`` its frame's
    carrier w_c; ``frame`` "rotating" integrates Omega_full in the carrier frame, "lab" integrates H_lab and
    transforms back (the same propagator; a check). ``dt_ns``: Magnus step (ps steps: 1e-3 ns).
    """
    times, h = node_times(shape.tg_ns, dt_ns)
    env_i, env_q = shape.unit_envelopes(times)
    env_i, env_q = rotate(amplitude * env_i, amplitude * env_q, phase_rad)
    chis = np.atleast_1d(np.asarray(carrier_phases_rad, float))
    if frame == "rotating":
        w_i, w_q = full_quadratures(env_i, env_q, times, carrier_rad_ns, chis[:, None])
        return pulse_propagators(op, w_i, w_q, h)
    if frame != "lab":
        raise ValueError(f"frame must be 'rotating' or 'lab', not {frame!r}")
    field = line_field(env_i, env_q, times, carrier_rad_ns, chis[:, None])
    u_lab = pulse_propagators(lab_operator(op, carrier_rad_ns), 2.0 * field, np.zeros_like(field), h)
    n = np.arange(op.levels)
    d = np.exp(1j * np.multiply.outer(chis, n))  # D(chi) diagonals (B, d)
    back = np.exp(1j * carrier_rad_ns * shape.tg_ns * n)
    return d[:, :, None] * (back[:, None] * u_lab) * d[:, None, :].conj()


def bloch_siegert_coefficients(op: DrivenTransmon, carrier_rad_ns: float) -> np.ndarray:
    """c_l (ns/rad): second-order shift of level l, c_l |Omega|^2 (rad/ns), from the counter-rotating terms.

    Transition l-1 <-> l (lab frequency w_l, coupling lambda_l) is pushed apart by lambda_l^2 |Omega|^2 / (4 (w_l + w_c)):
    level l up, level l-1 down. For a two-level system driven on resonance the transition moves by
    lambda^2 |Omega|^2 / (4 w): the Bloch-Siegert shift. The top level of a truncated transmon misses its upper partner.
    """
    lab = np.real(np.diag(lab_operator(op, carrier_rad_ns).h0))
    lam = 2.0 * np.real(np.diag(op.hx, -1))  # hx[l, l-1] = lambda_l / 2
    push = lam**2 / (4.0 * (np.diff(lab) + carrier_rad_ns))
    c = np.zeros(op.levels)
    c[1:] += push
    c[:-1] -= push
    return c


def full_train_propagators(op: DrivenTransmon, shape, amplitude: float, carrier_rad_ns: float, phase_step_rad: float,
                           n_pulses: int, buffer_ns: float, dt_ns: float, carrier_phases_rad=(0.0,)) -> np.ndarray:
    """Propagators (B, d, d) of n pulses with drive phases phi, 2 phi, ..., each followed by t_b, without the RWA.

    Pulse j starts at t0_j = (j - 1)(t_g + t_b), so its carrier phase is chi + w_c t0_j (one stack entry per chi at
    the first pulse); the RWA counterpart is :func:`wahwah.physics.propagate.train_propagators`.
    """
    chis = np.atleast_1d(np.asarray(carrier_phases_rad, float))
    wait = idle(op, buffer_ns)
    total = np.broadcast_to(np.eye(op.levels, dtype=complex), (len(chis), op.levels, op.levels))
    for j in range(1, n_pulses + 1):
        start = (j - 1) * (shape.tg_ns + buffer_ns)
        u = full_propagators(op, shape, amplitude, carrier_rad_ns, dt_ns, chis + carrier_rad_ns * start,
                             phase_rad=j * phase_step_rad)
        total = wait @ u @ total
    return total
