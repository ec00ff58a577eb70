"""Any number of transmons under any set of simultaneously active carriers, one transmon at a time.

The supplement's model has no transmon-transmon coupling, so the joint propagator is the tensor
product of per-transmon ones: transmon k evolves under the sum of every active carrier's field.
In the frame of a reference carrier r (RWA), with hx_kc, hy_kc built from drive c's couplings to k,

    H_k(t) = h0_k^(r) + sum_c [Re z_kc(t) hx_kc + Im z_kc(t) hy_kc],
    z_kc(t) = A_c (I_c + i Q_c)(t - t0_c) exp(i (phi_c + (w_r - w_c) t)).

Each transmon is integrated in the frame of the first tone's carrier (so that one tone reproduces
:func:`wahwah.physics.propagate.pulse_propagator` and :func:`wahwah.physics.superop.pulse_superop`
exactly) with the same fourth-order commutator-free Magnus scheme, then taken to the output frame
(by default the transmon's own qubit frame). Open transmons: the Liouvillian L0 of each ensemble member
plus the drive terms, exponentiated with scipy (``superop``'s conventions, column stacking).

Two pulses at once (:class:`PairSuperops`): in transmon k's own frame a pair started at t0 with drive
phases (phi_1, phi_2) depends on theta_c = phi_c + (w_k - w_c) t0 only through
S_k(theta_1, theta_2) = P(theta_1) S_k(0, psi) P(theta_1)^dagger, psi = theta_2 - theta_1 (a common phase
is a frame rotation); psi = phi_2 - phi_1 + (w_1 - w_2) t0 is the same for every transmon. S_k(0, psi)
is stored as its trigonometric interpolant on an odd grid of K relative phases (Fourier coefficients
C_m, |m| <= (K - 1)/2); its convergence in K is tested against direct computation.
Time in ns, angular frequencies in rad/ns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from wahwah.physics.decoherence import Noise, collapse_operators
from wahwah.physics.device import TWO_PI, Device
from wahwah.physics.engine import Batch, OpenSystem, member_apply
from wahwah.physics.model import ladder_terms, number_operator
from wahwah.physics.propagate import _A1, _A2, _NODES, chain, expm_hermitian, n_steps, phase_rotation
from wahwah.physics.pulses import rotate
from wahwah.physics.superop import frame_phases


@dataclass(frozen=True)
class Tone:
    """One pulse of a carrier: ``shape`` (anything with ``unit_envelopes`` and ``tg_ns``), amplitude
    (rad/ns), drive phase (rad) and start time t0 (ns)."""

    carrier: str
    shape: object
    amplitude: float
    phase_rad: float = 0.0
    t0_ns: float = 0.0

    @property
    def end_ns(self) -> float:
        return self.t0_ns + self.shape.tg_ns


def window(tones: list[Tone]) -> tuple[float, float]:
    """(first start, last end) of the tones (ns)."""
    return min(t.t0_ns for t in tones), max(t.end_ns for t in tones)


def tone_quadratures(device: Device, tone: Tone, frame: str, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Re z, Im z)(t) of ``tone`` seen from the frame of carrier ``frame`` (rad/ns)."""
    i, q = tone.shape.unit_envelopes(np.asarray(t, float) - tone.t0_ns)
    offset = TWO_PI * (device.carrier_GHz(frame) - device.carrier_GHz(tone.carrier))
    return rotate(tone.amplitude * i, tone.amplitude * q, tone.phase_rad + offset * np.asarray(t, float))


def _grid(t_ns: tuple[float, float], dt_ns: float) -> tuple[list[np.ndarray], float]:
    """Node times of each Magnus step over [t_start, t_end] (two arrays (n,)) and the step h."""
    n = n_steps(t_ns[1] - t_ns[0], dt_ns)
    h = (t_ns[1] - t_ns[0]) / n
    starts = np.arange(n) * h
    return [t_ns[0] + starts + node * h for node in _NODES], h


def _drive_ops(device: Device, transmon: str, tones: list[Tone], levels: int) -> list[tuple[np.ndarray, np.ndarray]]:
    return [ladder_terms(device.lambdas(tone.carrier, transmon, levels)) for tone in tones]


def _frame_change(device: Device, transmon: str, source: str, target: str, levels: int,
                  t_ns: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Diagonals of W(t_end), W(t_start), W(t) = exp(i (w_source - w_target) n t): U_target = W(te) U W(ts)^dag."""
    rate = TWO_PI * (device.carrier_GHz(source) - device.carrier_GHz(target))
    return phase_rotation(levels, -rate * t_ns[1]), phase_rotation(levels, -rate * t_ns[0])


def transmon_propagator(device: Device, transmon: str, tones: list[Tone], levels: int, dt_ns: float,
                        t_ns: tuple[float, float] | None = None, frame: str | None = None) -> np.ndarray:
    """Propagator (d, d) of ``transmon`` under all ``tones`` over ``t_ns`` (default: their window).

    Output in the frame of carrier ``frame`` (default: the transmon's own qubit frame, the drive named after it).
    """
    t_ns = window(tones) if t_ns is None else t_ns
    ref = tones[0].carrier
    h0 = np.diag(device.frame_energies(transmon, ref, levels)).astype(complex)
    ops = _drive_ops(device, transmon, tones, levels)
    nodes, h = _grid(t_ns, dt_ns)
    hams = []
    for t in nodes:
        ham = h0 + 0.0 * t[:, None, None]
        for tone, (hx, hy) in zip(tones, ops):
            omega_i, omega_q = tone_quadratures(device, tone, ref, t)
            ham = ham + omega_i[:, None, None] * hx + omega_q[:, None, None] * hy
        hams.append(ham)
    first = expm_hermitian(_A2 * hams[0] + _A1 * hams[1], h)
    second = expm_hermitian(_A1 * hams[0] + _A2 * hams[1], h)
    u = chain(second @ first)
    end, start = _frame_change(device, transmon, ref, transmon if frame is None else frame, levels, t_ns)
    return end[:, None] * u * start[None, :].conj()


def _liouvillian_drive(hx: np.ndarray, hy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it
    return qutip.liouvillian(qutip.Qobj(hx)).full(), qutip.liouvillian(qutip.Qobj(hy)).full()


def open_l0(device: Device, transmon: str, frame: str, levels: int, noise: Noise, detunings) -> np.ndarray:
    """L0 (M, D, D) of every member in the frame of carrier ``frame``: member m adds detunings[m] * n."""
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it
    c_ops = collapse_operators(noise, levels)
    h0 = qutip.Qobj(np.diag(device.frame_energies(transmon, frame, levels)).astype(complex))
    n = qutip.Qobj(np.diag(number_operator(levels)))
    return np.array([qutip.liouvillian(h0 + float(dw) * n, c_ops).full() for dw in np.atleast_1d(detunings)])


def transmon_superop(device: Device, transmon: str, tones: list[Tone], levels: int, dt_ns: float, noise: Noise,
                     detunings, t_ns: tuple[float, float] | None = None, frame: str | None = None) -> np.ndarray:
    """Superoperators (M, D, D) of ``transmon`` under all ``tones``, one per ensemble member (detunings, rad/ns).

    Frames and window as :func:`transmon_propagator`.
    """
    t_ns = window(tones) if t_ns is None else t_ns
    ref = tones[0].carrier
    l0 = open_l0(device, transmon, ref, levels, noise, detunings)
    ops = [_liouvillian_drive(hx, hy) for hx, hy in _drive_ops(device, transmon, tones, levels)]
    nodes, h = _grid(t_ns, dt_ns)
    gens = []
    for t in nodes:
        drive = 0.0
        for tone, (lx, ly) in zip(tones, ops):
            omega_i, omega_q = tone_quadratures(device, tone, ref, t)
            drive = drive + omega_i[:, None, None] * lx + omega_q[:, None, None] * ly  # (n, D, D)
        gens.append(l0[:, None] + drive[None])  # (M, n, D, D)
    first = expm(h * (_A2 * gens[0] + _A1 * gens[1]))
    second = expm(h * (_A1 * gens[0] + _A2 * gens[1]))
    s = chain(np.moveaxis(second @ first, 1, 0))
    rate = TWO_PI * (device.carrier_GHz(ref) - device.carrier_GHz(transmon if frame is None else frame))
    end, start = frame_phases(levels, -rate * t_ns[1]), frame_phases(levels, -rate * t_ns[0])
    return end[:, None] * s * start[None, :].conj()


def phase_grid(points: int) -> np.ndarray:
    """The K (odd) relative phases 2 pi j / K of the interpolation grid."""
    if points < 1 or points % 2 == 0:
        raise ValueError(f"the relative-phase grid needs an odd number of points, not {points}")
    return TWO_PI * np.arange(points) / points


def fourier_coefficients(samples: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(orders m (K,), coefficients C_m (K, ...)) of the trigonometric interpolant of K samples on ``phase_grid``."""
    k = samples.shape[0]
    orders = np.arange(k) - (k - 1) // 2
    phases = phase_grid(k)
    weights = np.exp(-1j * np.outer(orders, phases)) / k  # (K orders, K phases)
    return orders, np.tensordot(weights, samples, axes=(1, 0))


def interpolate(orders: np.ndarray, coefficients: np.ndarray, psi) -> np.ndarray:
    """sum_m C_m exp(i m psi) for each psi (...,) -> (..., coefficient shape)."""
    e = np.exp(1j * np.multiply.outer(np.asarray(psi, float), orders))
    return np.tensordot(e, coefficients, axes=(-1, 0))


@dataclass(frozen=True)
class PairSuperops:
    """Two pulses of carriers (c1, c2), both started at 0 and of one duration, on each transmon.

    coefficients[k]: C_m (K, M, D, D) of S_k(0, psi) in k's own frame; offsets[k]: (w_k - w_c1, w_k - w_c2).
    """

    carriers: tuple[str, str]
    tg_ns: float
    orders: np.ndarray
    coefficients: dict[str, np.ndarray]
    offsets: dict[str, tuple[float, float]]

    def superop(self, transmon: str, theta1, theta2) -> np.ndarray:
        """S_k(theta_1, theta_2) (..., M, D, D) by interpolation (theta_c = phase_c + (w_k - w_c) t0)."""
        s = interpolate(self.orders, self.coefficients[transmon], np.asarray(theta2) - np.asarray(theta1))
        p = frame_phases(round(np.sqrt(s.shape[-1])), np.asarray(theta1)[..., None])
        return p[..., :, None] * s * p[..., None, :].conj()


def pair_superops(system: OpenSystem, first: Tone, second: Tone, transmons, points: int) -> PairSuperops:
    """:class:`PairSuperops` of two pulses (their phases and starts are ignored: 0) on ``transmons``,
    from direct computation on a grid of ``points`` (odd) relative phases."""
    if not np.isclose(first.shape.tg_ns, second.shape.tg_ns):
        raise ValueError("a simultaneous pair needs pulses of one duration")
    psi = phase_grid(points)
    tg = first.shape.tg_ns
    coefficients, offsets = {}, {}
    for k in transmons:
        samples = []
        for p in psi:
            tones = [Tone(first.carrier, first.shape, first.amplitude), Tone(second.carrier, second.shape,
                                                                            second.amplitude, float(p))]
            samples.append(transmon_superop(system.device, k, tones, system.levels, system.dt_ns, system.noise[k],
                                            system.detunings[k], t_ns=(0.0, tg)))
        orders, coefficients[k] = fourier_coefficients(np.array(samples))
        offsets[k] = (system.offset(k, first.carrier), system.offset(k, second.carrier))
    return PairSuperops((first.carrier, second.carrier), tg, orders, coefficients, offsets)


def pair_pulse(batch: Batch, pair: PairSuperops, phase1: np.ndarray, phase2: np.ndarray) -> Batch:
    """Both pulses of ``pair`` on every sequence of ``batch``, starting now, with drive phases (n,) each."""
    k = batch.transmon
    theta1 = np.asarray(phase1, float) + pair.offsets[k][0] * batch.t
    theta2 = np.asarray(phase2, float) + pair.offsets[k][1] * batch.t
    p = frame_phases(batch.system.levels, theta1)[:, None, :]  # (n, 1, D^2)
    half = batch.system.jump(k, pair.tg_ns / 2)
    v = batch.v if half is None else half @ batch.v
    w = p.conj() * v
    terms = np.stack([member_apply(c, w) for c in pair.coefficients[k]], axis=1)  # (n, K, M, D^2)
    e = np.exp(1j * np.multiply.outer(theta2 - theta1, pair.orders))  # (n, K)
    v = p * np.einsum("nq,nqmi->nmi", e, terms)
    batch.v = v if half is None else half @ v
    batch.t += pair.tg_ns
    return batch
