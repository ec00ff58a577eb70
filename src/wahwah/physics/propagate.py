"""Fast propagators of one driven transmon and their frame conjugations.

Pulses are integrated with the fourth-order commutator-free Magnus scheme (two
exponentials per step at the Gauss-Legendre nodes) on a uniform grid over [0, tg];
its accuracy is checked in tests against QuTiP's ODE solver with tight tolerances.
Arrays of shape (..., d, d); time in ns, energies in rad/ns.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from wahwah.physics.model import DrivenTransmon
from wahwah.physics.pulses import Shape, rotate

if TYPE_CHECKING:  # annotations only: QuTiP is imported where it is used
    import qutip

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


def node_times(tg_ns: float, dt_ns: float) -> tuple[np.ndarray, float]:
    """Times (2, n) of the two Gauss-Legendre nodes of each Magnus step, and the step h (ns)."""
    n = n_steps(tg_ns, dt_ns)
    h = tg_ns / n
    return np.arange(n)[None, :] * h + np.array(_NODES)[:, None] * h, h


def held_step_ns(tg_ns: float, dt_ns: float, rate_GSps: float) -> float:
    """Magnus step (ns) no longer than dt that divides every sample of a clock of ``rate_GSps`` over [0, tg].

    On such steps a zero-order-held pulse (:func:`wahwah.physics.pulses.zero_order_hold`) is
    constant, so the Magnus scheme is exact for it. Raises ValueError unless t_g * rate is an integer.
    """
    samples = tg_ns * rate_GSps
    if samples < 1 or abs(samples - round(samples)) > 1e-9:
        raise ValueError(f"t_g = {tg_ns:g} ns is not a whole number of samples at {rate_GSps:g} GS/s")
    return 1.0 / (rate_GSps * n_steps(1.0 / rate_GSps, dt_ns))


def step_propagators(op: DrivenTransmon, shape: Shape, amplitude: float, dt_ns: float,
                     phase_rad: float = 0.0) -> np.ndarray:
    """Propagator of each Magnus step of a pulse (n, d, d), in the carrier frame; through ``op.line`` if set (then
    over t_g and the line's tail)."""
    if op.line is not None:
        from wahwah.physics.awg import on_line  # imported where used: awg imports this module

        dt_ns = shape.tg_ns / n_steps(shape.tg_ns, dt_ns)  # the steps of [0, t_g], continued over the tail
        shape = on_line(shape, op.line, dt_ns)
    times, h = node_times(shape.tg_ns, dt_ns)
    hams = []
    for t in times:
        omega_i, omega_q = shape.unit_envelopes(t)
        omega_i, omega_q = rotate(amplitude * omega_i, amplitude * omega_q, phase_rad)
        hams.append(op.h0 + omega_i[:, None, None] * op.hx + omega_q[:, None, None] * op.hy)
    first = expm_hermitian(_A2 * hams[0] + _A1 * hams[1], h)
    second = expm_hermitian(_A1 * hams[0] + _A2 * hams[1], h)
    return second @ first


def chain(steps: np.ndarray) -> np.ndarray:
    """Ordered product steps[-1] @ ... @ steps[0] by pairwise reduction (steps: (n, ..., d, d))."""
    steps = np.asarray(steps)
    while steps.shape[0] > 1:
        if steps.shape[0] % 2:
            eye = np.broadcast_to(np.eye(steps.shape[-1]), (1,) + steps.shape[1:])
            steps = np.concatenate([steps, eye], axis=0)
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
    """Propagator of a whole pulse (d, d), in the carrier frame. Through ``op.line``: over t_g and the line's tail,
    then the inverse free evolution over the tail (:func:`wahwah.physics.awg.on_line`): a t_g-long gate."""
    u = chain(step_propagators(op, shape, amplitude, dt_ns, phase_rad))
    return u if op.line is None else untail(op, op.line, shape.tg_ns, dt_ns) @ u


def untail(op: DrivenTransmon, line, tg_ns: float, dt_ns: float) -> np.ndarray:
    """exp(+i h0 t_tail) (d, d): the free evolution over ``line``'s tail after a pulse of ``tg_ns`` undone (the
    buffer after the pulse plays it; :func:`wahwah.physics.awg.on_line`)."""
    from wahwah.physics.awg import tail_ns  # imported where used: awg imports this module

    return np.diag(np.exp(1j * op.energies * tail_ns(line, tg_ns, dt_ns)))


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
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it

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


# Batched pulses: matrices stored "structure of arrays", (d, d, ...), so that products of
# many small matrices are d^3 vectorised multiplications instead of one BLAS call each.

def _mm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Matrix product of stacks in (d, d, ...) layout."""
    return np.einsum("ij...,jk...->ik...", a, b)


_TAYLOR = 1.0 / np.cumprod(np.r_[1.0, np.arange(1.0, 13.0)])  # 1/k!, k = 0..12


def expm_soa(x: np.ndarray, radius: float = 0.5) -> np.ndarray:
    """exp(x) of a stack (d, d, ...) by scaling and squaring a degree-12 Taylor series.

    Every matrix is scaled by the same 2^-s so that its 1-norm is at most ``radius``;
    the truncation error is then below 1e-13 (x = -i h H with H Hermitian here).
    """
    norm = float(np.max(np.sum(np.abs(x), axis=0))) if x.size else 0.0
    s = max(0, int(np.ceil(np.log2(max(norm, 1e-300) / radius))))
    x = x / 2.0**s
    d = x.shape[0]
    eye = np.eye(d).reshape((d, d) + (1,) * (x.ndim - 2))
    x2 = _mm(x, x)
    x3 = _mm(x2, x)
    x4 = _mm(x2, x2)
    blocks = [c[0] * eye + c[1] * x + c[2] * x2 + c[3] * x3 for c in _TAYLOR[:12].reshape(3, 4)]
    out = blocks[2] + _TAYLOR[12] * x4  # Paterson-Stockmeyer: B0 + x4 (B1 + x4 (B2 + c12 x4))
    out = blocks[1] + _mm(x4, out)
    out = blocks[0] + _mm(x4, out)
    for _ in range(s):
        out = _mm(out, out)
    return out


def pulse_propagators(op: DrivenTransmon, omega_i: np.ndarray, omega_q: np.ndarray, h: float) -> np.ndarray:
    """Propagators (B, d, d) of B pulses given their quadratures at the Magnus nodes.

    ``omega_i``, ``omega_q``: (B, 2, n) in rad/ns at :func:`node_times`; the same fourth-
    order commutator-free Magnus scheme as :func:`step_propagators`, batched over pulses.
    """
    h0, hx, hy = (m[:, :, None, None] for m in (op.h0, op.hx, op.hy))
    hams = [h0 + omega_i[None, None, :, k] * hx + omega_q[None, None, :, k] * hy for k in range(2)]
    first = expm_soa(-1j * h * (_A2 * hams[0] + _A1 * hams[1]))
    second = expm_soa(-1j * h * (_A1 * hams[0] + _A2 * hams[1]))
    steps = np.moveaxis(_mm(second, first), (0, 1), (-2, -1))  # (B, n, d, d)
    return chain(np.moveaxis(steps, 1, 0))


def embed(state: np.ndarray, levels: int) -> np.ndarray:
    """A qubit (or shorter) state vector padded with zeros to ``levels``."""
    out = np.zeros(levels, dtype=complex)
    out[: len(state)] = state
    return out


def train_propagators(u_pulse: np.ndarray, op: DrivenTransmon, phase_step_rad, n_pulses: int,
                      buffer_ns: float) -> np.ndarray:
    """Propagator of n pulses with phases phi, 2 phi, ..., each followed by t_b.

    ``phase_step_rad`` may be an array: the result is then a stack (..., d, d).
    """
    phis = np.asarray(phase_step_rad, dtype=float)
    wait = idle(op, buffer_ns)
    total = np.broadcast_to(np.eye(op.levels, dtype=complex), phis.shape + wait.shape).copy()
    for j in range(1, n_pulses + 1):
        total = wait @ with_phase(u_pulse, j * phis) @ total
    return total
