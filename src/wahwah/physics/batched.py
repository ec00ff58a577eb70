"""Batched pulse propagators: the fourth-order commutator-free Magnus steps of many pulses at once.

Speed (benchmarks/bench_landscape.py): the envelopes are time-symmetric (Omega_I even and
Omega_Q odd about t_g / 2) and the drive terms real-symmetric / imaginary-antisymmetric,
so the Magnus steps of the second half are the transposes of those of the first half and
the pulse propagator is U = V^T V, V the first half's: half the exponentials. The step
exponentials are taken in cache-sized blocks, each matrix scaled by its own power of two,
with the middle of the drift's energy range taken out (a global phase, put back).
"""

from __future__ import annotations

import numpy as np

from wahwah.physics.model import DrivenTransmon
from wahwah.physics.propagate import _A1, _A2, _TAYLOR


# Fast propagators. Exponentials of stacks (N, d, d) in blocks that stay in cache (the
# stacked matmul of numpy beats einsum on small matrices; block size from a scan of 256 to
# 16384 matrices), each matrix scaled by its own 2^-s to 1-norm <= _RADIUS (truncation of
# the degree-12 Taylor series below 1e-13, as in wahwah.physics.propagate.expm_soa). A stack
# whose matrices all have 1-norm <= _RADIUS16 (the longer Magnus steps of landscape.dt_ns)
# takes the degree-16 series instead, unscaled (truncation 1 / 17! < 3e-15): one matmul more
# than degree 12, one fewer than degree 12 with a squaring.
_BLOCK = 2048
_RADIUS = 0.5
_RADIUS16 = 1.0
_COEFFS = np.zeros((3, 4))  # Paterson-Stockmeyer blocks B_j = sum_k c_{4j+k} x^k, B_2 also + c_12 x^4
_COEFFS[:, :3] = _TAYLOR[:12].reshape(3, 4)[:, 1:]
_COEFFS[2, 3] = _TAYLOR[12]
_COEFFS0 = _TAYLOR[:12].reshape(3, 4)[:, 0]
_TAYLOR16 = 1.0 / np.cumprod(np.r_[1.0, np.arange(1.0, 17.0)])  # 1/k!, k = 0..16
_COEFFS16 = np.zeros((4, 4))  # blocks B_j = sum_k c_{4j+k} x^k, j = 0..3, B_3 also + c_16 x^4
_COEFFS16[:, :3] = _TAYLOR16[:16].reshape(4, 4)[:, 1:]
_COEFFS16[3, 3] = _TAYLOR16[16]
_COEFFS16_0 = _TAYLOR16[:16].reshape(4, 4)[:, 0]


def _series(x: np.ndarray, coeffs: np.ndarray, coeffs0: np.ndarray) -> np.ndarray:
    """Paterson-Stockmeyer sum B0 + x4 (B1 + x4 (... + x4 B_last)) of a stack (N, d, d); B_j from ``coeffs``
    (rows: the coefficients of x, x^2, x^3, x^4) and ``coeffs0`` (of the identity)."""
    n, d, _ = x.shape
    powers = np.empty((4, n, d, d), complex)
    powers[0] = x
    np.matmul(x, x, out=powers[1])
    np.matmul(powers[1], x, out=powers[2])
    np.matmul(powers[1], powers[1], out=powers[3])
    blocks = (coeffs @ powers.reshape(4, -1).view(float)).view(complex).reshape(len(coeffs), n, d, d)
    diag = np.arange(d)
    blocks[:, :, diag, diag] += coeffs0[:, None, None]
    out = np.matmul(powers[3], blocks[-1])
    for j in range(len(coeffs) - 2, 0, -1):
        out += blocks[j]
        out = np.matmul(powers[3], out, out=blocks[j + 1])
    out += blocks[0]
    return out


def _taylor(x: np.ndarray) -> np.ndarray:
    """exp(x) of a stack (N, d, d) of 1-norm <= _RADIUS: B0 + x4 (B1 + x4 (B2 + c12 x4))."""
    return _series(x, _COEFFS, _COEFFS0)


def _taylor16(x: np.ndarray) -> np.ndarray:
    """exp(x) of a stack (N, d, d) of 1-norm <= _RADIUS16: B0 + x4 (B1 + x4 (B2 + x4 (B3 + c16 x4)))."""
    return _series(x, _COEFFS16, _COEFFS16_0)


def expm_stack(x: np.ndarray, norm: np.ndarray | None = None) -> np.ndarray:
    """exp(x) of a stack (N, d, d), each matrix by scaling and squaring with its own scale.

    ``norm``: upper bounds (N,) of the matrices' 1-norms, if known (else computed).
    """
    if norm is None:
        norm = np.max(np.sum(np.abs(x), axis=-2), axis=-1)
    scale = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / _RADIUS))).astype(int)
    if scale.max(initial=0) == 0 or np.max(norm, initial=0.0) <= _RADIUS16:
        # no scaling, contiguous blocks: degree 12 (the usual case at dt = 0.2 ns) or 16
        taylor = _taylor if scale.max(initial=0) == 0 else _taylor16
        if len(x) <= _BLOCK:
            return taylor(x)
        return np.concatenate([taylor(x[k: k + _BLOCK]) for k in range(0, len(x), _BLOCK)])
    order = np.argsort(scale, kind="stable")
    sorted_scale = scale[order]
    out = np.empty_like(x)
    for s in np.unique(sorted_scale):
        lo, hi = np.searchsorted(sorted_scale, [s, s + 1])
        for start in range(lo, hi, _BLOCK):
            index = order[start: min(start + _BLOCK, hi)]
            y = _taylor(x[index] * 2.0 ** -int(s))
            for _ in range(int(s)):
                y = y @ y
            out[index] = y
    return out


def _chain(steps: np.ndarray) -> np.ndarray:
    """Ordered products steps[:, m-1] @ ... @ steps[:, 0] of a stack (B, m, d, d), pairwise."""
    while steps.shape[1] > 1:
        pairs = steps[:, 1::2] @ steps[:, 0:-1:2]
        steps = np.concatenate([pairs, steps[:, -1:]], axis=1) if steps.shape[1] % 2 else pairs
    return steps[:, 0]


def _is_symmetric(op: DrivenTransmon, omega_i: np.ndarray, omega_q: np.ndarray) -> bool:
    """Whether U = V^T V holds: Omega_I even and Omega_Q odd about t_g / 2, hx symmetric, hy antisymmetric."""
    scale = max(float(np.max(np.abs(omega_i), initial=0.0)), float(np.max(np.abs(omega_q), initial=0.0)), 1e-300)
    mirror_i, mirror_q = omega_i[:, ::-1, ::-1], omega_q[:, ::-1, ::-1]  # node (k, j) <-> (n-1-k, 1-j)
    return (np.max(np.abs(omega_i - mirror_i), initial=0.0) <= 1e-12 * scale
            and np.max(np.abs(omega_q + mirror_q), initial=0.0) <= 1e-12 * scale
            and np.max(np.abs(op.hx - op.hx.T)) <= 1e-15 and np.max(np.abs(op.hy + op.hy.T)) <= 1e-15
            and not np.any(op.h0 - np.diag(np.diag(op.h0))))


def fast_propagators(op: DrivenTransmon, omega_i: np.ndarray, omega_q: np.ndarray, h: float,
                     qubit_block: bool = False) -> np.ndarray:
    """:func:`wahwah.physics.propagate.pulse_propagators` (B, d, d), or its qubit block (B, 2, 2).

    The same fourth-order commutator-free Magnus steps. For time-symmetric pulses
    (:func:`_is_symmetric`) step n-1-k is the transpose of step k (H(t_g - t) = H(t)^T), so
    U = V^T V with V the product of the first n // 2 steps (V^T S V for odd n, S the middle
    step); otherwise the whole chain is taken. The middle c of the drift's energy range
    is taken out of every exponent (it halves their norm: no squaring at dt = 0.2 ns) and
    put back as the phase exp(-i c t_g). Pulses go in groups whose step
    exponentials fill about one cache-sized block.
    """
    B, _, n = omega_i.shape
    d = op.levels
    symmetric = _is_symmetric(op, omega_i, omega_q)
    m = (n + 1) // 2 if symmetric else n
    energies = op.energies
    shift = 0.5 * (energies.max() + energies.min())
    # exponent of each half step: -i h (h0 / 2 + c_I hx + c_Q hy), A1 + A2 = 1/2
    terms = (-1j * h) * np.stack([0.5 * (op.h0 - shift * np.eye(d)), op.hx, op.hy]).reshape(3, d * d)
    columns = np.abs(terms).reshape(3, d, d).sum(axis=1)  # (3, d): column sums of |each term|
    wi, wq = omega_i[:, :, :m], omega_q[:, :, :m]
    coeffs = np.empty((B, 2, m, 3))
    coeffs[..., 0] = 1.0
    coeffs[:, 0, :, 1], coeffs[:, 1, :, 1] = _A2 * wi[:, 0] + _A1 * wi[:, 1], _A1 * wi[:, 0] + _A2 * wi[:, 1]
    coeffs[:, 0, :, 2], coeffs[:, 1, :, 2] = _A2 * wq[:, 0] + _A1 * wq[:, 1], _A1 * wq[:, 0] + _A2 * wq[:, 1]
    phase = np.exp(-1j * shift * n * h)
    out = np.empty((B, 2, 2) if qubit_block else (B, d, d), complex)
    group = max(1, _BLOCK // (2 * m))
    for g in range(0, B, group):
        c = coeffs[g: g + group]
        b = len(c)
        c = c.reshape(-1, 3)
        bound = np.max(np.abs(c) @ columns, axis=1)  # triangle inequality, column by column
        ex = expm_stack((c @ terms).reshape(-1, d, d), bound).reshape(b, 2, m, d, d)
        steps = ex[:, 1] @ ex[:, 0]  # (b, m, d, d)
        if not symmetric:
            u = _chain(steps)
            out[g: g + b] = phase * (u[:, :2, :2] if qubit_block else u)
            continue
        half = _chain(steps[:, : n // 2]) if n > 1 else np.broadcast_to(np.eye(d, dtype=complex), (b, d, d))
        inner = steps[:, m - 1] @ half if n % 2 else half
        left = np.swapaxes(half, -1, -2)
        out[g: g + b] = phase * (left[:, :2] @ inner[:, :, :2] if qubit_block else left @ inner)
    return out
