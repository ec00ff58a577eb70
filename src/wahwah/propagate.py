"""Fast propagators of one driven transmon and their frame conjugations.

Pulses are integrated with the fourth-order commutator-free Magnus scheme (two
exponentials per step at the Gauss-Legendre nodes) on a uniform grid over [0, tg];
its accuracy is checked in tests against QuTiP's ODE solver with tight tolerances.
Arrays of shape (..., d, d); time in ns, energies in rad/ns.
"""

from __future__ import annotations

import numpy as np
import qutip

from .model import DrivenTransmon
from .pulses import Shape, rotate

_C = np.sqrt(3.0) / 6.0
_NODES = (0.5 - _C, 0.5 + _C)
_A1, _A2 = (3.0 - 2.0 * np.sqrt(3.0)) / 12.0, (3.0 + 2.0 * np.sqrt(3.0)) / 12.0


def expm_hermitian(h: np.ndarray, dt: float) -> np.ndarray:
    """exp(-i dt h) for a stack of Hermitian matrices h (..., d, d)."""
    w, v = np.linalg.eigh(h)
    return (v * np.exp(-1j * dt * w)[..., None, :]) @ np.swapaxes(v.conj(), -1, -2)


def n_steps(tg_ns: float, dt_ns: float) -> int:
    """Number of Magnus steps covering [0, tg] with steps no longer than dt."""
    return max(1, int(np.ceil(tg_ns / dt_ns - 1e-9)))


def step_propagators(op: DrivenTransmon, shape: Shape, amplitude: float, dt_ns: float,
                     phase_rad: float = 0.0) -> np.ndarray:
    """Propagator of each Magnus step of a pulse (n, d, d), in the carrier frame."""
    n = n_steps(shape.tg_ns, dt_ns)
    h = shape.tg_ns / n
    starts = np.arange(n) * h
    hams = []
    for node in _NODES:
        omega_i, omega_q = shape.unit_envelopes(starts + node * h)
        omega_i, omega_q = rotate(amplitude * omega_i, amplitude * omega_q, phase_rad)
        hams.append(op.h0 + omega_i[:, None, None] * op.hx + omega_q[:, None, None] * op.hy)
    first = expm_hermitian(_A2 * hams[0] + _A1 * hams[1], h)
    second = expm_hermitian(_A1 * hams[0] + _A2 * hams[1], h)
    return second @ first


def chain(steps: np.ndarray) -> np.ndarray:
    """Ordered product steps[-1] @ ... @ steps[0] by pairwise reduction (axis 0 is time).

    Further leading axes (e.g. ensemble members) are carried along.
    """
    steps = np.asarray(steps)
    while steps.shape[0] > 1:
        if steps.shape[0] % 2:
            pad = np.broadcast_to(np.eye(steps.shape[-1]), (1,) + steps.shape[1:])
            steps = np.concatenate([steps, pad], axis=0)
        steps = steps[1::2] @ steps[0::2]
    return steps[0]


def cumulative(steps: np.ndarray) -> np.ndarray:
    """Partial products: out[k] = steps[k] @ ... @ steps[0]."""
    out = np.empty_like(steps)
    acc = np.eye(steps.shape[-1], dtype=complex)
    for k, step in enumerate(steps):
        acc = step @ acc
        out[k] = acc
    return out


def pulse_propagator(op: DrivenTransmon, shape: Shape, amplitude: float, dt_ns: float,
                     phase_rad: float = 0.0) -> np.ndarray:
    """Propagator of a whole pulse (d, d), in the carrier frame."""
    return chain(step_propagators(op, shape, amplitude, dt_ns, phase_rad))


def phase_rotation(levels: int, phase_rad) -> np.ndarray:
    """Diagonal of D(phi) = exp(i phi n); phase_rad may be an array (..., d)."""
    return np.exp(1j * np.multiply.outer(np.asarray(phase_rad, dtype=float), np.arange(levels)))


def with_phase(u: np.ndarray, phase_rad) -> np.ndarray:
    """Propagator of the same pulse with drive phase phi: D(phi) U D(phi)^dagger.

    Valid because the drive phase only multiplies |l><l-1| by exp(i phi) and the
    energies commute with n; phase_rad may be an array, giving a stack.
    """
    d = phase_rotation(u.shape[-1], phase_rad)
    return d[..., :, None] * u * d[..., None, :].conj()


def idle(op: DrivenTransmon, duration_ns: float) -> np.ndarray:
    """Free evolution exp(-i h0 t) (diagonal h0) as a d x d matrix."""
    return np.diag(np.exp(-1j * op.energies * duration_ns))


def reference_propagator(h0: qutip.Qobj, hx: qutip.Qobj, hy: qutip.Qobj, shape: Shape,
                         amplitude: float, phase_rad: float = 0.0, atol: float = 1e-12,
                         rtol: float = 1e-11) -> np.ndarray:
    """Slow direct integration with QuTiP's ODE solver (adaptive, tight tolerances)."""

    def coeff(which: int):
        def f(t):
            i, q = shape.unit_envelopes(np.array([t]))
            i, q = rotate(amplitude * i, amplitude * q, phase_rad)
            return float((i, q)[which][0])
        return f

    ham = qutip.QobjEvo([h0, [hx, coeff(0)], [hy, coeff(1)]])
    opts = {"atol": atol, "rtol": rtol, "max_step": shape.tg_ns / 200, "nsteps": 10**6}
    u = qutip.propagator(ham, shape.tg_ns, options=opts)
    return u.full()
