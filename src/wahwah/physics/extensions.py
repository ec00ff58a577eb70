"""Physics beyond the supplement's model (issue 20 §2): each piece a switch of the device's ``extensions``.

Every switch defaults to off (:class:`wahwah.physics.device.Extensions`), and off each function
here returns the supplement's operators or pulse exactly. Units: rad/ns, ns, MHz/GHz as named.

* **Bus exchange** (``bus_coupling_MHz`` = J/2pi): both transmons couple to the bus resonator
  (5.16 GHz, below both); eliminating it (dispersive, |g| << |f_k - f_bus|) leaves
  H_J = J (a_a^dag a_b + a_a a_b^dag), a_k the transmon ladder with matrix elements sqrt(l) (the
  transmon's charge matrix elements to first order in its anharmonicity). H_J conserves the total
  excitation number, so it is the same in every common rotating frame. It couples |1a1b> and |0a2b>
  (sqrt2 J, detuned by delta) and |1a0b>, |0a1b> (J, detuned by f01^b - f01^a).
* **Line distortion** (``line_bandwidth_MHz``): each pulse as the robustness stage's AWG model plays
  it (:mod:`wahwah.physics.awg`: sampled on the clock, held, low-pass filtered), :class:`Distorted`.
* **Frequency-dependent couplings** (``coupling_slopes_per_GHz``): lambda_l(f_c + f) = lambda_l + s_l f
  on the pulse's spectrum. In this frame the envelope component exp(-i w t) of Omega = Omega_I + i Omega_Q
  drives at the lab frequency w_c + w, so transition l sees
  Omega_l(t) = lambda_l Omega(t) + (s_l / 2pi) i dOmega/dt   (s_l in 1/GHz, t in ns),
  the first-order spectral weighting (exact for a linear lambda(f)). The derivative is taken where the
  envelope is smooth: a jump of a truncated envelope (DRAG's Q at the edges) would add a delta kick of
  (s_l / 2pi) i (jump), which the Magnus nodes (inside each step) never sample, and the line smooths anyway.
"""

from __future__ import annotations

import numpy as np

from wahwah.physics.awg import on_line
from wahwah.physics.device import TWO_PI, Device, Extensions
from wahwah.physics.model import drive_line_of, driven_transmon, ladder_terms
from wahwah.physics.propagate import _A1, _A2, chain, expm_hermitian, node_times
from wahwah.physics.pulses import Shape, rotate

BUS_GHZ = 5.16  # supplement, "Device": the bus resonator's fundamental


def annihilation(levels: int) -> np.ndarray:
    """Transmon ladder a (d x d): <l-1|a|l> = sqrt(l)."""
    return np.diag(np.sqrt(np.arange(1, levels, dtype=float)), 1).astype(complex)


def bus_exchange(levels: int, coupling_MHz: float) -> np.ndarray:
    """H_J = J (a_a^dag a_b + h.c.) (d^2 x d^2, rad/ns, Q_a first in the tensor), J/2pi = ``coupling_MHz``."""
    a = annihilation(levels)
    hop = np.kron(a.conj().T, a)
    return TWO_PI * 1e-3 * coupling_MHz * (hop + hop.conj().T)


def coupled_pair(device: Device, drive: str, levels: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H0, Hx, Hy) (d^2 x d^2, rad/ns) of both transmons under ``drive``'s carrier with the bus exchange of
    ``device.extensions`` (J = 0: the product Hamiltonian of :func:`wahwah.physics.model.two_transmon_operators`)."""
    a, b = (driven_transmon(device, k, drive, levels) for k in ("qa", "qb"))
    eye = np.eye(levels)

    def full(attr: str) -> np.ndarray:
        return np.kron(getattr(a, attr), eye) + np.kron(eye, getattr(b, attr))

    return full("h0") + bus_exchange(levels, device.extensions.bus_coupling_MHz), full("hx"), full("hy")


def _magnus(hams: list, h: float) -> np.ndarray:
    """Whole-pulse propagator from the Hamiltonians (n, D, D) at the two Gauss-Legendre nodes of each step
    (the commutator-free fourth-order Magnus scheme of :func:`wahwah.physics.propagate.step_propagators`)."""
    first = expm_hermitian(_A2 * hams[0] + _A1 * hams[1], h)
    return chain(expm_hermitian(_A1 * hams[0] + _A2 * hams[1], h) @ first)


def pair_propagator(h0: np.ndarray, hx: np.ndarray, hy: np.ndarray, shape: Shape, amplitude: float,
                    dt_ns: float) -> np.ndarray:
    """Propagator of a pulse on the pair (fourth-order commutator-free Magnus, as :mod:`propagate`)."""
    times, h = node_times(shape.tg_ns, dt_ns)
    hams = []
    for t in times:
        oi, oq = shape.unit_envelopes(t)
        hams.append(h0 + amplitude * (oi[:, None, None] * hx + oq[:, None, None] * hy))
    return _magnus(hams, h)


def bus_coupling_MHz(g_a_MHz: float, g_b_MHz: float, f_a_GHz: float, f_b_GHz: float,
                     f_bus_GHz: float = BUS_GHZ) -> float:
    """J/2pi (MHz) of two transmons coupled to one resonator (g_k/2pi each): J = g_a g_b (1/D_a + 1/D_b) / 2,
    D_k = f_k - f_bus (dispersive elimination of the bus, Blais et al. 2007 / Majer et al. 2007)."""
    d_a, d_b = 1e3 * (f_a_GHz - f_bus_GHz), 1e3 * (f_b_GHz - f_bus_GHz)
    return 0.5 * g_a_MHz * g_b_MHz * (1.0 / d_a + 1.0 / d_b)


def line_shape(shape: Shape, extensions: Extensions, dt_ns: float = 1e-3):
    """The pulse the transmons see: ``shape`` itself without line distortion, else :class:`Distorted` over t_g
    and the filter's tail (:func:`wahwah.physics.awg.on_line`, the tail in whole steps of ``dt_ns``)."""
    return on_line(shape, drive_line_of(extensions), dt_ns)


def slopes(device: Device, drive: str, transmon: str, levels: int) -> np.ndarray:
    """s_l (1/GHz) of ``drive``'s couplings to ``transmon``'s transitions l = 1 .. levels-1 (missing: 0)."""
    given = list(device.extensions.coupling_slopes_per_GHz.get(drive, {}).get(transmon, []))
    return np.array((given + [0.0] * levels)[: levels - 1], float)


def lorentzian_slope_per_GHz(coupling: float, f_resonator_GHz: float, f_GHz: float) -> float:
    """d lambda / d f (1/GHz) of a coupling ``coupling`` at f set by a readout resonator's filter far off its
    resonance: lambda(f) ~ 1 / |f_r - f| (|f_r - f| >> kappa), so d lambda / d f = lambda / (f_r - f)."""
    return coupling / (f_resonator_GHz - f_GHz)


def transition_envelopes(shape: Shape, amplitude: float, lambdas: np.ndarray, slopes_per_GHz: np.ndarray,
                         t: np.ndarray, phase_rad: float = 0.0, step_ns: float = 1e-4) -> tuple[np.ndarray, np.ndarray]:
    """(Omega_I,l, Omega_Q,l) (L, *t.shape), rad/ns: the envelope each transition l sees,
    lambda_l Omega + (s_l / 2pi) i dOmega/dt (module docstring; dOmega/dt by central differences)."""
    t = np.asarray(t, float)
    oi, oq = rotate(*(amplitude * x for x in shape.unit_envelopes(t)), phase_rad)
    lo, hi = (rotate(*(amplitude * x for x in shape.unit_envelopes(t + s)), phase_rad) for s in (-step_ns, step_ns))
    di, dq = ((h - l) / (2 * step_ns) for h, l in zip(hi, lo))
    lam = np.asarray(lambdas, float).reshape((-1,) + (1,) * t.ndim)
    k = np.asarray(slopes_per_GHz, float).reshape((-1,) + (1,) * t.ndim) / TWO_PI
    return lam * oi - k * dq, lam * oq + k * di


def spectral_propagator(device: Device, transmon: str, drive: str, levels: int, shape: Shape, amplitude: float,
                        dt_ns: float, phase_rad: float = 0.0) -> np.ndarray:
    """Propagator (d x d, carrier frame) of ``transmon`` under a pulse of ``drive`` with the frequency-dependent
    couplings of ``device.extensions`` (zero slopes: :func:`wahwah.physics.propagate.pulse_propagator`)."""
    op = driven_transmon(device, transmon, drive, levels)
    lam = device.lambdas(drive, transmon, levels)
    parts = [ladder_terms(np.eye(levels - 1)[l]) for l in range(levels - 1)]
    hx, hy = np.stack([p[0] for p in parts]), np.stack([p[1] for p in parts])
    times, h = node_times(shape.tg_ns, dt_ns)
    hams = []
    for t in times:
        oi, oq = transition_envelopes(shape, amplitude, lam, slopes(device, drive, transmon, levels), t, phase_rad)
        hams.append(op.h0 + np.einsum("ln,lij->nij", oi, hx) + np.einsum("ln,lij->nij", oq, hy))
    return _magnus(hams, h)
