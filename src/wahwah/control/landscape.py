"""Leakage landscapes: max over phi of P2b against the Wah-Wah modulation (A_m, f_m), Fig. S3.

At every grid point the Q_a pulse is calibrated (A_theta and beta, the criterion of
:func:`wahwah.gates.calibrate`), then four back-to-back Q_a pulses with phases phi, 2 phi,
3 phi, 4 phi (each followed by t_b) act on Q_b, which starts in (|0> + i|1>)/sqrt 2; the
map is the largest final P2b over ``n_phases`` values of phi in [0, 2 pi). One Q_b
propagator per point serves every phase (a drive phase is a frame rotation), and only the
Q_b state is carried through the train. Pulses are calibrated a wave of grid rows at a
time: rows from A_m = 0 outward, the two rows at equal distance from A_m = 0 in one stack
(a row is warm-started by quadratic extrapolation from the three rows nearer A_m = 0, so
it can only start once they are done); the A_m = 0 row is one pulse (f_m does nothing
there). The Newton iterations of a wave are one stack (:func:`calibrate_stack`), converged
pulses leave it.
Points without a valid pulse (no in-phase area, failed calibration, gate error above
``max_gate_error``) are invalid: NaN.

Speed (benchmarks/bench_landscape.py): the envelopes are time-symmetric (Omega_I even and
Omega_Q odd about t_g / 2) and the drive terms real-symmetric / imaginary-antisymmetric,
so the Magnus steps of the second half are the transposes of those of the first half and
the pulse propagator is U = V^T V, V the first half's: half the exponentials. The step
exponentials are taken in cache-sized blocks, each matrix scaled by its own power of two,
with the middle of the drift's energy range taken out (a global phase, put back).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from scipy.optimize import minimize

from wahwah.physics.device import Device
from wahwah.control.gates import (ANGLE_TOLERANCE, BatchCalibration, calibrate, gate_errors, internal_leakages,
                                  rotation_angles)
from wahwah.physics.model import DrivenTransmon, driven_transmon, f12_shift, frame_shifted
from wahwah.physics.propagate import _A1, _A2, _TAYLOR, embed, node_times, phase_rotation
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, Shape, has_area


# Leakage probe (Figs. 2, S2, S3): Q_a in |0>, Q_b in (|0> + i|1>)/sqrt2, so P1b = 0.5.
INITIAL_STATES = {
    "qa": np.array([1.0, 0.0]),
    "qb": np.array([1.0, 1.0j]) / np.sqrt(2.0),
}


@dataclass(frozen=True)
class Panel:
    """Everything one landscape panel (bias point, t_g, theta) needs; rad/ns, ns."""

    op_a: DrivenTransmon
    op_b: DrivenTransmon
    lambda1: float
    tg_ns: float
    theta: float
    sigma_ns: float
    edge_offset: bool
    dt_ns: float
    n_pulses: int
    buffer_ns: float
    n_phases: int
    max_gate_error: float
    beta_start_ns: float
    tol: float
    max_iter: int

    def shape(self, Am: float, fm_MHz: float, beta_ns: float = 1.0) -> Shape:
        return Shape(self.tg_ns, Am, fm_MHz, beta_ns, sigma_ns=self.sigma_ns, edge_offset=self.edge_offset)

    @property
    def phases(self) -> np.ndarray:
        """Phase steps phi (rad), n_phases values in [0, 2 pi)."""
        return 2 * np.pi * np.arange(self.n_phases) / self.n_phases


def make_panel(device: Device, tg_ns: float, theta: str, pulses: dict, numerics: dict, settings: dict,
               drive: str = "qa", spectator: str = "qb") -> Panel:
    """Panel of ``device`` at gate time ``tg_ns`` and angle ``theta`` ('pi' or 'pi/2').

    op_a: transmon ``drive`` under its own carrier (the gate); op_b: ``spectator`` under the same carrier (the
    probe, started in (|0> + i|1>)/sqrt2). The defaults are the paper's pair: Q_a driving, Q_b the spectator.
    """
    levels = numerics["levels"]
    return Panel(
        op_a=driven_transmon(device, drive, drive, levels), op_b=driven_transmon(device, spectator, drive, levels),
        lambda1=float(device.lambdas(drive, drive, levels)[0]), tg_ns=float(tg_ns), theta=THETAS[theta],
        sigma_ns=pulses["sigma_over_tg"] * float(tg_ns), edge_offset=pulses["edge_offset"],
        dt_ns=numerics["dt_ns"], n_pulses=settings["n_pulses"], buffer_ns=settings["buffer_ns"],
        n_phases=settings["n_phases"], max_gate_error=settings["max_gate_error"],
        beta_start_ns=settings["beta_start_ns"], tol=settings["calibration_tol"],
        max_iter=settings["max_iterations"])


@dataclass(frozen=True)
class Envelopes:
    """Unit quadratures of B shapes at the Magnus nodes: Omega_I = A i, Omega_Q = A beta q."""

    first_estimate: np.ndarray  # (B,) area-preserving A_theta, rad/ns (NaN: no area)
    i: np.ndarray  # (B, 2, n)
    q: np.ndarray  # (B, 2, n), for beta = 1 ns
    h: float


@lru_cache(maxsize=65536)
def _unit_area(tg_ns: float, Am: float, fm_MHz: float, sigma_ns: float, edge_offset: bool) -> float:
    """In-phase area (ns) of the unit shape, cached: every row of a panel shares its f_m values."""
    return Shape(tg_ns, Am, fm_MHz, 0.0, sigma_ns=sigma_ns, edge_offset=edge_offset).area()


@lru_cache(maxsize=4096)
def _unit_envelopes(tg_ns: float, dt_ns: float, Am: float, fm_MHz: float, sigma_ns: float,
                    edge_offset: bool) -> np.ndarray:
    """(Omega_I, Omega_Q / beta) (2, 2, n) of the unit shape at the Magnus nodes, cached (read-only)."""
    times, _ = node_times(tg_ns, dt_ns)
    out = np.array(Shape(tg_ns, Am, fm_MHz, 1.0, sigma_ns=sigma_ns, edge_offset=edge_offset).unit_envelopes(times))
    out.setflags(write=False)
    return out


def envelopes(panel: Panel, Am, fm_MHz) -> Envelopes:
    """Envelopes and first amplitude estimates of the shapes (Am[k], fm_MHz[k]).

    Envelopes and in-phase areas are linear in A_m: e = e0 + A_m (e1(f_m) - e0), e0 and e1
    those of A_m = 0 and A_m = 1 (one quadrature and one envelope per distinct f_m).
    """
    Am, fm = np.atleast_1d(np.asarray(Am, float)), np.atleast_1d(np.asarray(fm_MHz, float))
    times, h = node_times(panel.tg_ns, panel.dt_ns)
    key = (panel.sigma_ns, panel.edge_offset)
    a0 = _unit_area(panel.tg_ns, 0.0, 0.0, *key)
    fs, inverse = np.unique(fm, return_inverse=True)
    a1 = np.array([_unit_area(panel.tg_ns, 1.0, float(f), *key) for f in fs])
    area = a0 + Am * (a1[inverse] - a0)
    first = np.where(has_area(area, panel.tg_ns), panel.theta / (panel.lambda1 * np.where(area > 0, area, 1.0)),
                     np.nan)
    e0 = _unit_envelopes(panel.tg_ns, panel.dt_ns, 0.0, 0.0, *key)  # (2 quadratures, 2 nodes, n)
    e1 = np.array([_unit_envelopes(panel.tg_ns, panel.dt_ns, 1.0, float(f), *key) for f in fs]) - e0
    quads = e0 + Am[:, None, None, None] * e1[inverse]  # (B, 2, 2, n)
    return Envelopes(first, quads[:, 0], quads[:, 1], h)


# Fast propagators. Exponentials of stacks (N, d, d) in blocks that stay in cache (the
# stacked matmul of numpy beats einsum on small matrices; block size from a scan of 256 to
# 16384 matrices), each matrix scaled by its own 2^-s to 1-norm <= _RADIUS (truncation of
# the degree-12 Taylor series below 1e-13, as in wahwah.physics.propagate.expm_soa).
_BLOCK = 2048
_RADIUS = 0.5
_COEFFS = np.zeros((3, 4))  # Paterson-Stockmeyer blocks B_j = sum_k c_{4j+k} x^k, B_2 also + c_12 x^4
_COEFFS[:, :3] = _TAYLOR[:12].reshape(3, 4)[:, 1:]
_COEFFS[2, 3] = _TAYLOR[12]
_COEFFS0 = _TAYLOR[:12].reshape(3, 4)[:, 0]


def _taylor(x: np.ndarray) -> np.ndarray:
    """exp(x) of a stack (N, d, d) of 1-norm <= _RADIUS: B0 + x4 (B1 + x4 (B2 + c12 x4))."""
    n, d, _ = x.shape
    powers = np.empty((4, n, d, d), complex)
    powers[0] = x
    np.matmul(x, x, out=powers[1])
    np.matmul(powers[1], x, out=powers[2])
    np.matmul(powers[1], powers[1], out=powers[3])
    blocks = (_COEFFS @ powers.reshape(4, -1).view(float)).view(complex).reshape(3, n, d, d)
    diag = np.arange(d)
    blocks[:, :, diag, diag] += _COEFFS0[:, None, None]
    out = np.matmul(powers[3], blocks[2])
    out += blocks[1]
    out = np.matmul(powers[3], out, out=blocks[2])
    out += blocks[0]
    return out


def expm_stack(x: np.ndarray, norm: np.ndarray | None = None) -> np.ndarray:
    """exp(x) of a stack (N, d, d), each matrix by scaling and squaring with its own scale.

    ``norm``: upper bounds (N,) of the matrices' 1-norms, if known (else computed).
    """
    if norm is None:
        norm = np.max(np.sum(np.abs(x), axis=-2), axis=-1)
    scale = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / _RADIUS))).astype(int)
    if scale.max(initial=0) == 0:  # the usual case at dt = 0.2 ns: no scaling, contiguous blocks
        if len(x) <= _BLOCK:
            return _taylor(x)
        return np.concatenate([_taylor(x[k: k + _BLOCK]) for k in range(0, len(x), _BLOCK)])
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
            and np.allclose(op.hx, op.hx.T, rtol=0, atol=1e-15) and np.allclose(op.hy, -op.hy.T, rtol=0, atol=1e-15)
            and np.allclose(op.h0, np.diag(np.diag(op.h0)), rtol=0, atol=0))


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


def propagators(op: DrivenTransmon, env: Envelopes, index, amplitude, beta_ns, qubit_block: bool = False) -> np.ndarray:
    """Propagators (len(index), d, d) of pulses ``index`` of ``env`` with A (rad/ns) and beta (ns).

    ``qubit_block``: only the qubit block (len(index), 2, 2), all a calibration needs.
    """
    a = np.asarray(amplitude, float)[:, None, None]
    b = np.asarray(beta_ns, float)[:, None, None]
    return fast_propagators(op, a * env.i[index], a * b * env.q[index], env.h, qubit_block=qubit_block)


def train_leakage(panel: Panel, u_b: np.ndarray, phases=None) -> np.ndarray:
    """Final P2b (B, len(phases)) of the train of ``panel.n_pulses`` pulses u_b (B, d, d), phases phi, 2 phi, ...

    Pulse j is D_j U D_j^dagger with D_j = exp(i j phi n) and the waits W commute with D,
    so the state is U (W D(-phi) U)^(n-1) D(-phi) psi0 up to a diagonal phase; only the Q_b
    state is carried: a matrix-vector product per pulse and phase.
    """
    phases = panel.phases if phases is None else np.asarray(phases, float)
    op = panel.op_b
    rotate = phase_rotation(op.levels, -phases)  # (P, d): D(-phi)
    step = rotate * np.exp(-1j * op.energies * panel.buffer_ns)  # W D(-phi)
    ut = np.swapaxes(u_b, -1, -2)[:, None]  # (B, 1, d, d): row vectors times U^T
    psi = (rotate * embed(INITIAL_STATES["qb"], op.levels))[None, :, None, :] @ ut  # (B, P, 1, d)
    for _ in range(panel.n_pulses - 1):
        psi = (psi * step[:, None, :]) @ ut
    return np.abs(psi[:, :, 0, 2]) ** 2


def leakage(panel: Panel, env: Envelopes, amplitude, beta_ns) -> tuple[np.ndarray, np.ndarray]:
    """(max over phi of the final P2b, the phi of that maximum) of each pulse of ``env``."""
    u_b = propagators(panel.op_b, env, np.arange(len(env.i)), amplitude, beta_ns)
    p2 = train_leakage(panel, u_b)  # (B, n_phases)
    k = np.argmax(p2, axis=1)
    return p2[np.arange(len(p2)), k], panel.phases[k]


# Robust design: the worst case over delta errors, Q_b's f12 moved with its f01 kept (Q_a's gate
# does not move: the transmons share no coupling).

def delta_offsets(robust_MHz: float, points: int) -> np.ndarray:
    """Offsets (MHz) of delta of a worst case over delta +- ``robust_MHz``: ``points`` spanning it; [0] for 0."""
    return np.linspace(-robust_MHz, robust_MHz, points) if robust_MHz > 0 else np.zeros(1)


def shifted_panel(panel: Panel, offset_MHz: float) -> Panel:
    """``panel`` with Q_b's f12 moved by ``offset_MHz``, f01 kept: delta moves by it, Q_a's gate does not."""
    return replace(panel, op_b=frame_shifted(panel.op_b, f12_shift(panel.op_b.levels, offset_MHz)))


def worst_leakage(panel: Panel, env: Envelopes, amplitude, beta_ns, offsets_MHz) -> np.ndarray:
    """Largest of :func:`leakage`'s max over phi (B,) over the delta offsets ``offsets_MHz``."""
    return np.max([leakage(shifted_panel(panel, o), env, amplitude, beta_ns)[0] for o in offsets_MHz], axis=0)


def worst_map(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, offsets_MHz) -> np.ndarray:
    """:func:`worst_leakage` (len(Am), len(fm_MHz)) of the calibrated pulses of a :func:`landscape` grid; NaN where
    it is invalid."""
    out = np.full(grid["max_P2b"].shape, np.nan)
    valid = grid["valid"]
    if valid.any():
        A, F = np.meshgrid(np.asarray(Am, float), np.asarray(fm_MHz, float), indexing="ij")
        out[valid] = worst_leakage(panel, envelopes(panel, A[valid], F[valid]),
                                   grid["A_theta_MHz"][valid] / MHZ_PER_RAD_NS, grid["beta_ns"][valid], offsets_MHz)
    return out


_STENCIL = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0], [1.0, 1.0]])


def calibrate_stack(propagate, theta: float, x0, beta0, tol: float = 1e-7, max_iter: int = 40, step: float = 1e-4,
                    radius=(0.05, 0.3)) -> BatchCalibration:
    """Minimise the gate error of B pulses at once over (x = A / A_est, beta): the criterion of ``gates.calibrate``.

    ``propagate(index, x, beta)`` returns the propagators (or qubit blocks) of pulses ``index``
    with amplitude factor x and DRAG beta (ns). Damped Newton iterations on finite differences
    (spacing ``step``), steps kept in a box ``radius`` (shrunk on rejection), batched over all
    unconverged pulses; converged when the Newton step is below ``tol`` in x and beta. Two savings: the mixed
    second derivative (the fifth stencil point) is taken at a pulse's first iteration and
    after a rejected step only (the gradient and the diagonal of the Hessian are central
    differences at every iteration, so the minimum found is the same; the mixed term only
    sets the rate), and a pulse whose Newton step is already below ``tol`` stops without
    propagating that step.
    """
    p = np.column_stack([np.asarray(x0, float), np.asarray(beta0, float)])
    n = len(p)
    u = propagate(np.arange(n), p[:, 0], p[:, 1])
    f = gate_errors(u, theta)
    box = np.tile(np.asarray(radius, float), (n, 1))
    mixed = np.full(n, np.nan)  # d2f / dx dbeta, NaN: take it afresh
    converged = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=int)
    for _ in range(max_iter):
        a = np.flatnonzero(~converged & np.isfinite(f))
        if not len(a):
            break
        iterations[a] += 1
        fresh = np.isnan(mixed[a])
        counts = np.where(fresh, 5, 4)
        rows = np.repeat(np.arange(len(a)), counts)
        which = np.arange(len(rows)) - np.repeat(np.cumsum(counts) - counts, counts)  # stencil point of each
        index = a[rows]
        pts = p[index] + step * _STENCIL[which]
        fs = np.full((len(a), 5), np.nan)
        fs[rows, which] = gate_errors(propagate(index, pts[:, 0], pts[:, 1]), theta)
        f0 = f[a]
        g = np.column_stack([fs[:, 0] - fs[:, 1], fs[:, 2] - fs[:, 3]]) / (2 * step)
        hxx, hbb = (fs[:, 0] - 2 * f0 + fs[:, 1]) / step**2, (fs[:, 2] - 2 * f0 + fs[:, 3]) / step**2
        mixed[a[fresh]] = ((fs[:, 4] - fs[:, 0] - fs[:, 2] + f0) / step**2)[fresh]
        hxb = mixed[a]
        det = hxx * hbb - hxb**2
        positive = (hxx > 0) & (det > 0)
        newton = -np.column_stack([hbb * g[:, 0] - hxb * g[:, 1], hxx * g[:, 1] - hxb * g[:, 0]])
        newton /= np.where(positive, det, 1.0)[:, None]
        descent = -g / np.maximum(np.abs(np.column_stack([hxx, hbb])), 1e-12)
        s = np.where(positive[:, None], newton, descent)
        s *= np.minimum(1.0, np.min(box[a] / np.maximum(np.abs(s), 1e-300), axis=1))[:, None]
        done = positive & (np.max(np.abs(s), axis=1) < tol)
        converged[a[done]] = True
        t = np.flatnonzero(~done)  # the others try their step
        if not len(t):
            continue
        at, st = a[t], s[t]
        trial = p[at] + st
        ut = propagate(at, trial[:, 0], trial[:, 1])
        ft = gate_errors(ut, theta)
        better = ft < f[at]
        acc = at[better]
        p[acc], f[acc], u[acc] = trial[better], ft[better], ut[better]
        box[acc] = radius
        rejected = at[~better]
        box[rejected] = np.maximum(0.25 * np.abs(st[~better]), 1e-3 * tol)
        mixed[rejected] = np.nan
        converged[rejected[np.max(box[rejected], axis=1) < tol]] = True
    return BatchCalibration(p[:, 0], p[:, 1], u, f, converged, iterations)


FIELDS = ("max_P2b", "phase_of_max_rad", "gate_error", "internal_leakage", "rotation_angle_rad",
          "A_theta_MHz", "A_first_estimate_MHz", "beta_ns", "x", "valid", "converged", "iterations")


def evaluate(panel: Panel, Am, fm_MHz, x0, beta0) -> dict[str, np.ndarray]:
    """Calibrate the pulses (Am[k], fm_MHz[k]) from (x0 = A / A_est, beta0) and find their leakage.

    Returns arrays of :data:`FIELDS`; max_P2b is NaN where the point is invalid.
    """
    env = envelopes(panel, Am, fm_MHz)
    n = len(env.first_estimate)
    out = {k: np.full(n, np.nan) for k in FIELDS}
    out.update(valid=np.zeros(n, bool), converged=np.zeros(n, bool), iterations=np.zeros(n, int))
    ok = np.flatnonzero(np.isfinite(env.first_estimate) & np.isfinite(x0) & np.isfinite(beta0))
    if not len(ok):
        return out
    est = env.first_estimate

    def propagate(index, x, beta):
        k = ok[index]
        return propagators(panel.op_a, env, k, x * est[k], beta, qubit_block=True)

    cal = calibrate_stack(propagate, panel.theta, np.asarray(x0, float)[ok], np.asarray(beta0, float)[ok],
                          tol=panel.tol, max_iter=panel.max_iter)
    angle = rotation_angles(cal.u)
    _scatter(out, {"gate_error": cal.gate_error, "internal_leakage": internal_leakages(cal.u),
                    "rotation_angle_rad": angle, "A_theta_MHz": cal.x * est[ok] * MHZ_PER_RAD_NS,
                    "A_first_estimate_MHz": est[ok] * MHZ_PER_RAD_NS, "beta_ns": cal.beta_ns, "x": cal.x,
                    "converged": cal.converged, "iterations": cal.iterations}, ok)
    valid = (np.abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta) & (cal.gate_error <= panel.max_gate_error)
    good = ok[valid]
    out["valid"][good] = True
    if len(good):
        sub = Envelopes(est[good], env.i[good], env.q[good], env.h)
        out["max_P2b"][good], out["phase_of_max_rad"][good] = leakage(panel, sub, cal.x[valid] * est[good],
                                                                        cal.beta_ns[valid])
    return out


def _scatter(out: dict, values: dict, index) -> None:
    for key, value in values.items():
        out[key][index] = value


def drag_seed(panel: Panel) -> tuple[float, float]:
    """(A / A_est, beta) of the DRAG pulse by :func:`wahwah.gates.calibrate`: where rows start."""
    shape = panel.shape(0.0, 0.0, panel.beta_start_ns)
    gate = calibrate(panel.op_a, shape, panel.theta, panel.lambda1, panel.dt_ns, tol=panel.tol)
    return gate.amplitude / gate.first_estimate, gate.shape.beta_ns


def grid_axes(settings: dict) -> tuple[np.ndarray, np.ndarray]:
    """(A_m, f_m in MHz) axes of the landscape grid; A_m = 0 is on the grid exactly."""
    Am = np.linspace(settings["Am_min"], settings["Am_max"], settings["n_Am"])
    Am[np.argmin(np.abs(Am))] = 0.0
    return Am, np.linspace(settings["fm_min_MHz"], settings["fm_max_MHz"], settings["n_fm"])


def landscape(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, log=None) -> dict[str, np.ndarray]:
    """Arrays of :data:`FIELDS`, each (len(Am), len(fm_MHz)), over the grid."""
    x_seed, beta_seed = drag_seed(panel)
    nf = len(fm_MHz)
    grid = {k: np.full((len(Am), nf), np.nan) for k in FIELDS}
    grid.update(valid=np.zeros(grid["x"].shape, bool), converged=np.zeros(grid["x"].shape, bool),
                iterations=np.zeros(grid["x"].shape, int))
    zero = int(np.argmin(np.abs(Am)))
    # wave w: the rows zero + w and zero - w, each warm-started from the rows nearer A_m = 0
    waves = [[zero]] + [[k for k in (zero + w, zero - w) if 0 <= k < len(Am)] for w in range(1, len(Am))]
    for rows in filter(None, waves):
        guesses = []
        for k in rows:
            x0, b0 = np.full(nf, x_seed), np.full(nf, beta_seed)
            if k != zero:  # from the rows nearer A_m = 0: quadratic, else linear extrapolation, else the neighbour
                s = 1 if k > zero else -1
                rows_in = [np.array([grid["x"][k - j * s], grid["beta_ns"][k - j * s]])
                           for j in range(1, min(abs(k - zero), 3) + 1)]
                guess = rows_in[0]
                if len(rows_in) >= 2:
                    guess = np.where(np.isfinite(rows_in[1]), 2 * rows_in[0] - rows_in[1], guess)
                if len(rows_in) >= 3:
                    guess = np.where(np.isfinite(rows_in[1]) & np.isfinite(rows_in[2]),
                                     3 * rows_in[0] - 3 * rows_in[1] + rows_in[2], guess)
                take = np.isfinite(guess[0])
                x0[take], b0[take] = guess[0][take], guess[1][take]
            guesses.append((x0, b0))
        if rows == [zero] and Am[zero] == 0.0:  # DRAG: f_m does nothing, one pulse for the row
            one = evaluate(panel, [0.0], fm_MHz[:1], guesses[0][0][:1], guesses[0][1][:1])
            out = {key: np.repeat(value, nf) for key, value in one.items()}
        else:
            out = evaluate(panel, np.repeat(Am[rows], nf), np.tile(fm_MHz, len(rows)),
                           np.concatenate([g[0] for g in guesses]), np.concatenate([g[1] for g in guesses]))
        for j, k in enumerate(rows):
            row = {key: value[j * nf: (j + 1) * nf] for key, value in out.items()}
            for key in FIELDS:
                grid[key][k] = row[key]
            if log:
                log(f"A_m = {Am[k]:+.3f}: {row['valid'].sum()}/{nf} valid, "
                    f"min max_P2b = {np.nanmin(row['max_P2b']) if row['valid'].any() else np.nan:.3g}, "
                    f"iterations {row['iterations'].mean():.1f}")
    return grid


def valleys(values: np.ndarray, count: int) -> list[tuple[int, int]]:
    """Indices of the ``count`` lowest local minima (8-neighbourhood) of a map with NaN holes."""
    v = np.where(np.isfinite(values), values, np.inf)
    padded = np.pad(v, 1, constant_values=np.inf)
    neighbours = np.stack([padded[1 + di: padded.shape[0] - 1 + di, 1 + dj: padded.shape[1] - 1 + dj]
                           for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj])
    minima = np.argwhere(np.isfinite(v) & (v <= neighbours.min(axis=0)))
    minima = sorted(minima.tolist(), key=lambda ij: v[ij[0], ij[1]])
    return [tuple(ij) for ij in minima[:count]]


def point(panel: Panel, Am: float, fm_MHz: float, x0: float, beta0: float) -> dict:
    """:func:`evaluate` of one point, as a dict of scalars."""
    out = evaluate(panel, [Am], [fm_MHz], [x0], [beta0])
    return {k: v[0].item() for k, v in out.items()}


def _spacing(Am: np.ndarray, fm_MHz: np.ndarray) -> np.ndarray:
    """Grid spacing (A_m, f_m in MHz), the unit of distances on the grid."""
    return np.array([Am[1] - Am[0] if len(Am) > 1 else 0.1, fm_MHz[1] - fm_MHz[0] if len(fm_MHz) > 1 else 5.0])


def calibrated_point(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, am: float, fm: float) -> dict:
    """:func:`point` at (am, fm), calibrated from the nearest valid grid point's (A / A_est, beta)."""
    valid = np.argwhere(grid["valid"])
    if not len(valid):
        raise ValueError("no valid grid point to start from")
    scale = _spacing(Am, fm_MHz)
    nearest = tuple(valid[np.argmin(((Am[valid[:, 0]] - am) / scale[0]) ** 2
                                    + ((fm_MHz[valid[:, 1]] - fm) / scale[1]) ** 2)])
    return point(panel, am, fm, grid["x"][nearest], grid["beta_ns"][nearest])


def optimise(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, starts: int, max_evals: int,
             extra_starts=(), max_gate_error: float | None = None, offsets_MHz=None, log=None) -> list[dict]:
    """Minimise max_phi P2b over (A_m, f_m) with (A_theta, beta) calibrated at every point.

    Nelder-Mead on log10(max_phi P2b), from the ``starts`` deepest grid valleys and from
    ``extra_starts`` ((A_m, f_m) pairs, e.g. Table S3's), within the grid's bounds; each
    point is calibrated from the nearest valid grid point. Invalid points and points with a
    gate error above ``max_gate_error`` (default: the panel's) are rejected. Returns one :func:`point` dict per start
    (with Am, fm_MHz, start_Am, start_fm_MHz and feasible: valid and within the gate-error
    cap), in the order of the starts. ``offsets_MHz`` (delta offsets, MHz): a robust design, minimising instead
    the worst case over them (:func:`worst_leakage`, the key ``worst_P2b``; valleys of :func:`worst_map`).
    """
    lo, hi = np.array([Am.min(), fm_MHz.min()]), np.array([Am.max(), fm_MHz.max()])
    scale = _spacing(Am, fm_MHz)
    cap = panel.max_gate_error if max_gate_error is None else max_gate_error
    target = "max_P2b" if offsets_MHz is None else "worst_P2b"
    cache = {}

    def at(z) -> dict:
        key = tuple(np.round(z, 12))
        if key not in cache:
            r = calibrated_point(panel, Am, fm_MHz, grid, *z)
            if offsets_MHz is not None:
                r["worst_P2b"] = float(worst_leakage(panel, envelopes(panel, [z[0]], [z[1]]),
                                                     [r["A_theta_MHz"] / MHZ_PER_RAD_NS], [r["beta_ns"]],
                                                     offsets_MHz)[0]) if r["valid"] else np.nan
            cache[key] = r
        return cache[key]

    def cost(y) -> float:
        z = y * scale
        if np.any(z < lo) or np.any(z > hi):
            return 10.0
        r = at(z)
        return float(np.log10(max(r[target], 1e-16))) if r["valid"] and r["gate_error"] <= cap else 10.0

    values = grid["max_P2b"] if offsets_MHz is None else worst_map(panel, Am, fm_MHz, grid, offsets_MHz)
    allowed = np.where(grid["gate_error"] <= cap, values, np.nan)
    candidates = [(Am[i], fm_MHz[j]) for i, j in valleys(allowed, starts)] + list(extra_starts)
    results = []
    for z0 in candidates:
        y0 = np.asarray(z0, float) / scale
        simplex = [y0, y0 + [0.5, 0.0], y0 + [0.0, 0.5]]
        res = minimize(cost, y0, method="Nelder-Mead",
                       options={"initial_simplex": simplex, "xatol": 1e-3, "fatol": 1e-3, "maxfev": max_evals})
        z = res.x * scale
        if log:
            log(f"start (A_m, f_m) = ({z0[0]:+.3f}, {z0[1]:.2f} MHz) -> ({z[0]:+.4f}, {z[1]:.3f} MHz): "
                f"log10 {target} = {res.fun:.3f} ({res.nfev} evaluations)")
        results.append({"Am": float(z[0]), "fm_MHz": float(z[1]), "start_Am": float(z0[0]),
                        "start_fm_MHz": float(z0[1]), "feasible": res.fun < 10.0, **at(z)})
    return results


# The experiment's procedure for the measured maps of Fig. S3 (a, c).

def calibrate_amplitude(propagate, theta: float, x0, tol: float = 1e-7, max_iter: int = 40, step: float = 1e-4,
                        radius: float = 0.05) -> BatchCalibration:
    """A_theta alone (x = A / A_est) of B pulses whose beta is fixed: least gate error, damped Newton.

    ``propagate(index, x)`` returns the propagators (or qubit blocks) of pulses ``index``
    with amplitude factor x. Central differences (spacing ``step``), steps within a box
    ``radius`` shrunk on rejection, converged when the Newton step is below ``tol``: the
    one-dimensional form of :func:`calibrate_stack`. ``beta_ns`` of the result is NaN.
    """
    x = np.array(x0, float)
    n = len(x)
    u = propagate(np.arange(n), x)
    f = gate_errors(u, theta)
    box = np.full(n, float(radius))
    converged = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=int)
    for _ in range(max_iter):
        a = np.flatnonzero(~converged & np.isfinite(f))
        if not len(a):
            break
        iterations[a] += 1
        pts = x[a, None] + step * np.array([1.0, -1.0])
        fs = gate_errors(propagate(np.repeat(a, 2), pts.ravel()), theta).reshape(-1, 2)
        g = (fs[:, 0] - fs[:, 1]) / (2 * step)
        hxx = (fs[:, 0] - 2 * f[a] + fs[:, 1]) / step**2
        positive = hxx > 0
        s = -g / np.where(positive, hxx, np.maximum(np.abs(hxx), 1e-12))
        s = np.clip(s, -box[a], box[a])
        done = positive & (np.abs(s) < tol)
        converged[a[done]] = True
        t = np.flatnonzero(~done)
        if not len(t):
            continue
        at, st = a[t], s[t]
        ut = propagate(at, x[at] + st)
        ft = gate_errors(ut, theta)
        better = ft < f[at]
        acc = at[better]
        x[acc], f[acc], u[acc] = x[acc] + st[better], ft[better], ut[better]
        box[acc] = radius
        rejected = at[~better]
        box[rejected] = np.maximum(0.25 * np.abs(st[~better]), 1e-3 * tol)
        converged[rejected[box[rejected] < tol]] = True
    return BatchCalibration(x, np.full(n, np.nan), u, f, converged, iterations)


def calibrate_fixed_beta(panel: Panel, env: Envelopes, beta_ns, x0) -> BatchCalibration:
    """A_theta of the pulses of ``env`` on the panel's target at fixed beta (ns), from x0 = A / A_est.

    :func:`calibrate_amplitude` with the panel's tolerance; the amplitude is ``x * env.first_estimate``.
    """
    est, beta = env.first_estimate, np.asarray(beta_ns, float)

    def propagate(index, x):
        return propagators(panel.op_a, env, index, x * est[index], beta[index], qubit_block=True)

    return calibrate_amplitude(propagate, panel.theta, np.asarray(x0, float), tol=panel.tol, max_iter=panel.max_iter)


def boundary_beta(fm_MHz: np.ndarray, grid: dict) -> np.ndarray:
    """beta (ns) of the measured maps: at each A_m, linear in f_m between the calibrated betas of the f_m range's ends.

    Each end is the outermost column with a calibrated beta (the f_m = 0 end has none where
    A_m = 1: no in-phase area); a row with fewer than two such columns is NaN.
    """
    fm = np.asarray(fm_MHz, float)
    beta = np.full(grid["beta_ns"].shape, np.nan)
    for i, row in enumerate(grid["beta_ns"]):
        ends = np.flatnonzero(np.isfinite(row))
        if len(ends) < 2:
            continue
        lo, hi = ends[0], ends[-1]
        beta[i] = row[lo] + (row[hi] - row[lo]) * (fm - fm[lo]) / (fm[hi] - fm[lo])
    return beta


PROCEDURE_FIELDS = ("beta_ns", "A_theta_MHz", "x", "gate_error", "rotation_angle_rad", "valid", "converged",
                    "iterations", "max_P2b", "phase_of_max_rad", "max_P2b_panel_phases",
                    "max_P2b_calibrated_procedure_phases", "max_P2b_calibrated_union_phases",
                    "max_P2b_union_phases")


def measured_procedure(panel: Panel, Am: np.ndarray, fm_MHz: np.ndarray, grid: dict, n_phases: int,
                       log=None) -> dict[str, np.ndarray]:
    """The map by the experiment's procedure for Fig. S3 (a, c), beside the calibrated ``grid`` of :func:`landscape`.

    beta by :func:`boundary_beta` (optimised, i.e. calibrated, at the ends of the f_m range
    and linear in f_m between), A_theta calibrated at that beta (:func:`calibrate_amplitude`,
    from the grid's A / A_est), and the max of P2b over ``n_phases`` phases. Arrays
    (len(Am), len(fm_MHz)) of :data:`PROCEDURE_FIELDS`: ``max_P2b`` and its phase over the
    procedure's phases, ``max_P2b_panel_phases`` over the panel's (the procedure's beta
    alone), ``max_P2b_calibrated_procedure_phases`` the calibrated pulses over the
    procedure's phases (the phase grid alone), and both maxima over the union of the two
    phase grids (the largest of either, exactly). Invalid points (the rules of
    :func:`evaluate`) are NaN.
    """
    shape = grid["beta_ns"].shape
    out = {k: np.full(shape, np.nan) for k in PROCEDURE_FIELDS}
    out.update(valid=np.zeros(shape, bool), converged=np.zeros(shape, bool), iterations=np.zeros(shape, int))
    out["beta_ns"] = boundary_beta(fm_MHz, grid)
    A, F = np.meshgrid(np.asarray(Am, float), np.asarray(fm_MHz, float), indexing="ij")
    ok = np.flatnonzero((np.isfinite(out["beta_ns"]) & np.isfinite(grid["x"])).ravel())
    if not len(ok):
        return out
    env = envelopes(panel, A.ravel()[ok], F.ravel()[ok])
    est, beta = env.first_estimate, out["beta_ns"].ravel()[ok]
    cal = calibrate_fixed_beta(panel, env, beta, grid["x"].ravel()[ok])
    angle = rotation_angles(cal.u)
    flat = {k: v.reshape(-1) for k, v in out.items()}  # views
    for key, value in (("A_theta_MHz", cal.x * est * MHZ_PER_RAD_NS), ("x", cal.x), ("gate_error", cal.gate_error),
                       ("rotation_angle_rad", angle), ("converged", cal.converged), ("iterations", cal.iterations)):
        flat[key][ok] = value
    valid = (np.abs(angle - panel.theta) <= ANGLE_TOLERANCE * panel.theta) & (cal.gate_error <= panel.max_gate_error)
    good = ok[valid]
    flat["valid"][good] = True
    procedure_phases = 2 * np.pi * np.arange(n_phases) / n_phases
    phases = np.concatenate([procedure_phases, panel.phases])
    if len(good):
        sub = Envelopes(est[valid], env.i[valid], env.q[valid], env.h)
        p2 = train_leakage(panel, propagators(panel.op_b, sub, np.arange(len(good)), cal.x[valid] * est[valid],
                                              beta[valid]), phases)
        k = np.argmax(p2[:, :n_phases], axis=1)
        flat["max_P2b"][good] = p2[np.arange(len(good)), k]
        flat["phase_of_max_rad"][good] = procedure_phases[k]
        flat["max_P2b_panel_phases"][good] = p2[:, n_phases:].max(axis=1)
        flat["max_P2b_union_phases"][good] = p2.max(axis=1)
    calibrated = np.flatnonzero(grid["valid"].ravel())
    if len(calibrated):
        amplitude = grid["A_theta_MHz"].ravel()[calibrated] / MHZ_PER_RAD_NS
        sub = envelopes(panel, A.ravel()[calibrated], F.ravel()[calibrated])
        p2 = train_leakage(panel, propagators(panel.op_b, sub, np.arange(len(calibrated)), amplitude,
                                              grid["beta_ns"].ravel()[calibrated]), phases)
        flat["max_P2b_calibrated_procedure_phases"][calibrated] = p2[:, :n_phases].max(axis=1)
        flat["max_P2b_calibrated_union_phases"][calibrated] = p2.max(axis=1)
    if log:
        both = out["valid"] & grid["valid"]
        ratio = np.log10(out["max_P2b"][both] / grid["max_P2b"][both])
        log(f"measured procedure ({n_phases} phases): {out['valid'].sum()}/{out['valid'].size} valid, "
            f"log10(procedure / calibrated) median {np.median(ratio):+.3f}, range [{ratio.min():+.3f}, "
            f"{ratio.max():+.3f}], iterations {out['iterations'][out['valid']].mean():.1f}")
    return out
