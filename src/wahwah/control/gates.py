"""Gate calibration: find A_theta and beta so a pulse realises theta with least internal leakage.

The target transmon is simulated alone (the Hamiltonian has no transmon-transmon
coupling, so the spectator does not change the target's evolution), in the frame of its
own carrier. Errors are stated "up to virtual Z": a z rotation after the gate is free,
since a frame update of all later pulses absorbs it (its angle is reported).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wahwah.physics.model import DrivenTransmon
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import Shape, area_amplitude


ANGLE_TOLERANCE = 0.1  # relative: a calibrated gate may miss theta by at most 10 %


class CalibrationError(RuntimeError):
    """No pulse of the given shape realises the requested rotation."""


def internal_leakages(u: np.ndarray) -> np.ndarray:
    """Average population leaving the qubit subspace, 1 - ||U_q||_F^2 / 2, of a stack (..., d, d)."""
    return 1.0 - np.sum(np.abs(u[..., :2, :2]) ** 2, axis=(-2, -1)) / 2.0


def internal_leakage(u: np.ndarray) -> float:
    """Average population leaving the qubit subspace, 1 - ||U_q||_F^2 / 2."""
    return float(internal_leakages(u))


def rotation_angles(u: np.ndarray) -> np.ndarray:
    """Rotation angle of the qubit block, 2 atan2(|U01|+|U10|, |U00|+|U11|), of a stack (..., d, d)."""
    off = np.abs(u[..., 0, 1]) + np.abs(u[..., 1, 0])
    diag = np.abs(u[..., 0, 0]) + np.abs(u[..., 1, 1])
    return 2.0 * np.arctan2(off, diag)


def rotation_angle(u: np.ndarray) -> float:
    """Rotation angle of the qubit block, 2 atan2(|U01|+|U10|, |U00|+|U11|), in [0, pi]."""
    return float(rotation_angles(u))


def rx(theta: float) -> np.ndarray:
    """Ideal qubit rotation about x."""
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    return np.array([[c, -1j * s], [-1j * s, c]])


def _frame_terms(u: np.ndarray, theta: float) -> tuple[complex, complex]:
    """X, Y with Tr(Rx(theta)^dag Rz(-a) U_q) = X exp(ia/2) + Y exp(-ia/2)."""
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    return c * u[..., 0, 0] + 1j * s * u[..., 0, 1], c * u[..., 1, 1] + 1j * s * u[..., 1, 0]


def gate_errors(u: np.ndarray, theta: float) -> np.ndarray:
    """:func:`gate_error` of a stack of propagators (..., d, d)."""
    x, y = _frame_terms(u, theta)
    norm = np.sum(np.abs(u[..., :2, :2]) ** 2, axis=(-2, -1))
    return 1.0 - ((np.abs(x) + np.abs(y)) ** 2 + norm) / 6.0


def gate_error(u: np.ndarray, theta: float) -> float:
    """1 - average gate fidelity of the qubit block to Rx(theta) after the best virtual Z.

    A z rotation after the gate is a frame update of all later pulses (free in a
    sequence); its best angle gives |Tr| = |X| + |Y| exactly. Leakage counts as error:
    F = (|Tr(V^dag U_q)|^2 + Tr(U_q^dag U_q)) / 6.
    """
    return float(gate_errors(u, theta))


def virtual_z(u: np.ndarray, theta: float) -> float:
    """Angle (rad) of the z rotation the gate leaves behind, Rz(a) Rx(theta) ~ U_q."""
    x, y = _frame_terms(u, theta)
    return float(np.angle(y) - np.angle(x))


@dataclass(frozen=True)
class CalibratedGate:
    """A calibrated pulse: amplitude (rad/ns), beta (ns) and its quality."""

    shape: Shape
    amplitude: float
    first_estimate: float
    internal_leakage: float
    gate_error: float
    rotation_angle: float
    virtual_z_rad: float


def calibrate(op: DrivenTransmon, shape: Shape, theta: float, lambda1: float, dt_ns: float,
              fix_beta: bool = False, tol: float = 1e-6) -> CalibratedGate:
    """Calibrate A_theta (and beta unless ``fix_beta``) of ``shape`` on transmon ``op``.

    (A_theta, beta) minimise the gate error to Rx(theta) up to a virtual Z after the
    gate: the rotation angle must be theta, the phase error (the part of the Stark
    shift a frame update cannot absorb) vanish and the internal leakage be least. A starts from the
    area-preserving estimate, beta from ``shape.beta_ns``. Raises CalibrationError where
    the shape has no area or no amplitude comes within 10 % of the angle.
    """
    from scipy.optimize import minimize, minimize_scalar  # imported where used: 0.3 s per process

    try:
        first = area_amplitude(shape, theta, lambda1)
    except ValueError as exc:
        raise CalibrationError(str(exc)) from None

    def cost(x) -> float:
        a, beta = x[0] * first, (x[1] if len(x) > 1 else shape.beta_ns)
        return gate_error(pulse_propagator(op, shape.with_beta(beta), a, dt_ns), theta)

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
    if abs(angle - theta) > ANGLE_TOLERANCE * theta:
        raise CalibrationError(f"best pulse rotates by {angle:.4g} rad, not {theta:.4g}")
    return CalibratedGate(shape, a, first, internal_leakage(u), gate_error(u, theta), angle,
                          virtual_z(u, theta))


@dataclass(frozen=True)
class BatchCalibration:
    """Result of a batched calibration (``batch_calibration.calibrate_stack``) of B pulses.

    Arrays of length B; u is (B, d, d).
    """

    x: np.ndarray
    beta_ns: np.ndarray
    u: np.ndarray
    gate_error: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray


def pulse_virtual_z(op: DrivenTransmon, shape: Shape, amplitude: float, theta: float, dt_ns: float) -> float:
    """The z rotation (rad) a pulse leaves on its own transmon, Rz(a) Rx(theta) ~ U_q (the gate's virtual Z)."""
    return virtual_z(pulse_propagator(op, shape, amplitude, dt_ns), theta)
