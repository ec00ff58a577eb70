"""1-2 DRAG pulses: Rx12(theta) in the {|1>, |2>} block, on the carrier ``"<k>12"`` (f12 of k).

The criterion is :mod:`wahwah.control.gates`' shifted by one level: (A_theta, beta) minimise
1 - F of the {1, 2} block of the propagator to Rx12(theta) after the best z rotation of that
block, F = (|Tr(V^dag U_b)|^2 + Tr(U_b^dag U_b)) / 6, so leakage out of {1, 2} (to |0>
through the 0-1 transition, |Delta| from the carrier, and to |3>) counts as error. The
z rotation is a frame update of later pulses of the 1-2 carrier (``virtual_z_rad``, in the
carrier frame, as for 0-1 gates). The phase the pulse leaves on |0> relative to the block
(a Stark shift of the 0-1 transition) is reported as ``phase_0_rad``; it matters only for
states with 0-1 coherence and no 1-2 frame update can remove it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from wahwah.control.gates import (ANGLE_TOLERANCE, CalibrationError, _frame_terms, gate_errors, internal_leakages,
                                  rotation_angles, virtual_z)
from wahwah.control.gateset import gate_from_row
from wahwah.physics.device import TWO_PI, Device, carrier_12
from wahwah.physics.engine import GateSuperops, OpenSystem, gate_superops
from wahwah.physics.model import driven_transmon
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, Shape, area_amplitude


def block12(u: np.ndarray) -> np.ndarray:
    """The propagator seen from level 1 up, (..., d-1, d-1): its [:2, :2] block is the {1, 2} block."""
    return u[..., 1:, 1:]


def gate_errors_12(u: np.ndarray, theta: float) -> np.ndarray:
    """1 - F of the {1, 2} block to Rx12(theta) up to a virtual Z, for a stack (..., d, d)."""
    return gate_errors(block12(u), theta)


def phase_0(u: np.ndarray, theta: float, offset_rad_ns: float, tg_ns: float) -> float:
    """Phase (rad) the pulse leaves on |0> relative to the {1, 2} block, beyond free evolution.

    ``u``: the carrier-frame propagator (levels 0, 1, 2 at energies 0, offset, offset; offset =
    w01 - w12 = -anharmonicity). With its block ~ exp(i g) Rz(a) Rx(theta), the frame terms
    X, Y have arg X = g + a/2 and arg Y = g - a/2, so g = (arg X + arg Y) / 2; free evolution
    alone gives arg U_00 - g = offset t_g, so the result, arg U_00 - g - offset t_g, is the
    Stark shift of |0> (from the off-resonant 0-1 coupling), zero for an ideal 1-2 pulse.
    """
    x, y = _frame_terms(block12(u), theta)
    g = 0.5 * (np.angle(x) + np.angle(y))
    return float(np.angle(u[..., 0, 0] * np.exp(-1j * (g + offset_rad_ns * tg_ns))))


@dataclass(frozen=True)
class Gate12:
    """A calibrated 1-2 pulse: amplitude (rad/ns), beta (ns) and its quality (block {1, 2})."""

    transmon: str
    carrier: str
    theta: float
    shape: Shape
    amplitude: float
    first_estimate: float
    leakage: float
    gate_error: float
    rotation_angle: float
    virtual_z_rad: float
    phase_0_rad: float


def calibrate_12(device: Device, transmon: str, shape: Shape, theta: float, levels: int, dt_ns: float,
                 tol: float = 1e-6) -> Gate12:
    """Calibrate A_theta and beta of a Gaussian DRAG pulse on carrier ``"<transmon>12"``.

    The transmon alone, in the frame of the 1-2 carrier (its 1-2 transition resonant). A
    starts from the area estimate lambda_2 A area = theta, beta from ``shape.beta_ns``;
    Nelder-Mead on (A / A_est, beta). Raises CalibrationError if the best pulse misses
    theta by more than 10 % or ``levels`` < 3.
    """
    if levels < 3:
        raise CalibrationError("a 1-2 pulse needs at least three levels")
    carrier = carrier_12(transmon)
    op = driven_transmon(device, transmon, carrier, levels)
    lambda2 = float(device.lambdas(carrier, transmon, levels)[1])
    try:
        first = area_amplitude(shape, theta, lambda2)
    except ValueError as exc:
        raise CalibrationError(str(exc)) from None

    def propagator(x):
        return pulse_propagator(op, shape.with_beta(x[1]), x[0] * first, dt_ns)

    def cost(x) -> float:
        return float(gate_errors_12(propagator(x), theta))

    b0 = shape.beta_ns
    simplex = [[1.0, b0], [1.02, b0], [1.0, b0 + 0.2]]
    res = minimize(cost, simplex[0], method="Nelder-Mead",
                   options={"initial_simplex": simplex, "xatol": tol, "fatol": 1e-14, "maxiter": 4000})
    x = [float(res.x[0]), float(res.x[1])]
    u = propagator(x)
    angle = float(rotation_angles(block12(u)))
    if abs(angle - theta) > ANGLE_TOLERANCE * theta:
        raise CalibrationError(f"best 1-2 pulse rotates by {angle:.4g} rad, not {theta:.4g}")
    return Gate12(transmon, carrier, float(theta), shape.with_beta(x[1]), x[0] * first, first,
                  float(internal_leakages(block12(u))), cost(x), angle, virtual_z(block12(u), theta),
                  phase_0(u, theta, TWO_PI * (device.transmons[transmon].f01_GHz - device.carrier_GHz(carrier)),
                          shape.tg_ns))


def gate12_row(gate: Gate12, bias_point: int, tg_ns: float, theta: str) -> dict:
    """Row of the 1-2 pulse table: the gates-table columns ``gate_from_row`` reads, plus the carrier."""
    return {"bias_point": bias_point, "tg_ns": tg_ns, "target": gate.transmon, "carrier": gate.carrier,
            "envelope": "drag", "theta": theta, "parameters": "calibrated", "Am": 0.0, "fm_MHz": 0.0,
            "sigma_ns": gate.shape.sigma, "edge_offset": gate.shape.edge_offset, "beta_ns": gate.shape.beta_ns,
            "A_first_estimate_MHz": gate.first_estimate * MHZ_PER_RAD_NS,
            "A_theta_MHz": gate.amplitude * MHZ_PER_RAD_NS, "rotation_angle_rad": gate.rotation_angle,
            "gate_error": gate.gate_error, "leakage": gate.leakage, "virtual_z_rad": gate.virtual_z_rad,
            "phase_0_rad": gate.phase_0_rad}


def row12_superops(system: OpenSystem, row: pd.Series | dict, cache_dir=None) -> GateSuperops:
    """Superoperators (both transmons, qubit frames) of a row of the 1-2 pulse table, on its carrier."""
    shape, amplitude = gate_from_row(row)
    return gate_superops(system, shape, amplitude, str(row["carrier"]), cache_dir)
