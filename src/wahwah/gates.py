"""Gate calibration: find A_theta and beta so a pulse realises theta with least internal leakage.

The target transmon is simulated alone (the Hamiltonian has no transmon-transmon
coupling, so the spectator does not change the target's evolution), in the frame of its
own carrier. Errors are stated "up to virtual Z": z rotations before and after the gate
are free, as they are absorbed by the frame (pulse phases) in a sequence.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize, minimize_scalar

from .model import DrivenTransmon
from .propagate import pulse_propagator
from .pulses import Shape, area_amplitude


class CalibrationError(RuntimeError):
    """No pulse of the given shape realises the requested rotation."""


def internal_leakage(u: np.ndarray) -> float:
    """Average population leaving the qubit subspace, 1 - ||U_q||_F^2 / 2."""
    return float(1.0 - np.sum(np.abs(u[:2, :2]) ** 2) / 2.0)


def rotation_angle(u: np.ndarray) -> float:
    """Rotation angle of the qubit block, 2 atan2(|U01|+|U10|, |U00|+|U11|), in [0, pi]."""
    off = abs(u[0, 1]) + abs(u[1, 0])
    diag = abs(u[0, 0]) + abs(u[1, 1])
    return float(2.0 * np.arctan2(off, diag))


def _rz(a: float) -> np.ndarray:
    return np.diag([np.exp(-0.5j * a), np.exp(0.5j * a)])


def rx(theta: float) -> np.ndarray:
    """Ideal qubit rotation about x."""
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    return np.array([[c, -1j * s], [-1j * s, c]])


def average_gate_fidelity(u_q: np.ndarray, target: np.ndarray) -> float:
    """Average fidelity of a (possibly leaky) 2x2 block to a unitary target.

    F = (|Tr(V^dag U)|^2 + Tr(U^dag U)) / (d (d + 1)), d = 2.
    """
    overlap = abs(np.trace(target.conj().T @ u_q)) ** 2
    return float((overlap + np.real(np.trace(u_q.conj().T @ u_q))) / 6.0)


def gate_error_up_to_z(u: np.ndarray, theta: float) -> tuple[float, float, float]:
    """(error, z_before, z_after): 1 - max over z frames of the fidelity to Rx(theta).

    The best frame Rz(a) Rx(theta) Rz(b) is found from the four closed-form candidates
    that align the diagonal and off-diagonal terms, then refined.
    """
    u_q = u[:2, :2]
    target = rx(theta)

    def infidelity(ab):
        return 1.0 - average_gate_fidelity(_rz(-ab[0]) @ u_q @ _rz(-ab[1]), target)

    s = np.angle(u_q[0, 0]) - np.angle(u_q[1, 1])
    d = np.angle(u_q[1, 0]) - np.angle(u_q[0, 1])
    starts = [((s + d) / 2 + p, (s - d) / 2 + q) for p in (0, np.pi) for q in (0, np.pi)]
    best = min(starts, key=infidelity)
    res = minimize(infidelity, best, method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 400})
    return float(res.fun), float(res.x[0]), float(res.x[1])


@dataclass(frozen=True)
class CalibratedGate:
    """A calibrated pulse: amplitude (rad/ns), beta (ns) and its quality."""

    shape: Shape
    amplitude: float
    first_estimate: float
    internal_leakage: float
    gate_error: float
    rotation_angle: float


def error_bound(u: np.ndarray, theta: float) -> float:
    """Gate error to Rx(theta) up to z frames, aligning diagonal and off-diagonal phases.

    Uses |Tr| = cos(theta/2)(|U00|+|U11|) + sin(theta/2)(|U01|+|U10|), exact for a
    unitary qubit block and a lower bound on the error otherwise; cheap and smooth.
    """
    u_q = u[:2, :2]
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    overlap = (c * (abs(u_q[0, 0]) + abs(u_q[1, 1])) + s * (abs(u_q[0, 1]) + abs(u_q[1, 0]))) ** 2
    return float(1.0 - (overlap + np.sum(np.abs(u_q) ** 2)) / 6.0)


def calibrate(op: DrivenTransmon, shape: Shape, theta: float, lambda1: float, dt_ns: float,
              fix_beta: bool = False, tol: float = 1e-6) -> CalibratedGate:
    """Calibrate A_theta (and beta unless ``fix_beta``) of ``shape`` on transmon ``op``.

    (A_theta, beta) minimise the gate error to Rx(theta) up to z frames, which requires
    the rotation angle theta and penalises internal leakage; A starts from the
    area-preserving estimate, beta from ``shape.beta_ns``. Raises CalibrationError where
    the shape has no area or no amplitude comes within 10 % of the angle.
    """
    try:
        first = area_amplitude(shape, theta, lambda1)
    except ValueError as exc:
        raise CalibrationError(str(exc)) from None

    def cost(x) -> float:
        a, beta = x[0] * first, (x[1] if len(x) > 1 else shape.beta_ns)
        return error_bound(pulse_propagator(op, shape.with_beta(beta), a, dt_ns), theta)

    if fix_beta:
        res = minimize_scalar(lambda x: cost([x]), bounds=(0.6, 1.6), method="bounded",
                              options={"xatol": tol})
        x = [float(res.x), shape.beta_ns]
    else:
        simplex = [[1.0, shape.beta_ns], [1.02, shape.beta_ns], [1.0, shape.beta_ns + 0.2]]
        res = minimize(cost, simplex[0], method="Nelder-Mead",
                       options={"initial_simplex": simplex, "xatol": tol, "fatol": 1e-13,
                                "maxiter": 2000})
        x = [float(res.x[0]), float(res.x[1])]
    shape = shape.with_beta(x[1])
    a = x[0] * first
    u = pulse_propagator(op, shape, a, dt_ns)
    angle = rotation_angle(u)
    if abs(angle - theta) > 0.1 * theta:
        raise CalibrationError(f"best pulse rotates by {angle:.4g} rad, not {theta:.4g}")
    return CalibratedGate(shape, a, first, internal_leakage(u), gate_error_up_to_z(u, theta)[0], angle)
