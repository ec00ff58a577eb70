"""Decoherence model of one transmon: Lindblad terms plus a quasi-static 1/f ensemble.

Per transmon (times in us in the device file, rates here in 1/ns, detunings in rad/ns):

* relaxation 1->0 and 2->1: collapse operators sqrt(1/T1) |0><1| and sqrt(1/T1_21) |1><2|;
* white (Markovian) dephasing of rate gamma_phi: collapse operator sqrt(2 gamma_phi) n,
  so rho_01 and rho_12 decay at gamma_phi and rho_02 at 4 gamma_phi (level l shifts by l);
* the low-frequency (1/f) part: a quasi-static detuning delta_omega * n, Gaussian with
  standard deviation sigma, averaged over Gauss-Hermite nodes (one ensemble member a node);
  or, with a correlation time tau_c, a detuning that wanders: the sum of N telegraph
  fluctuators (an Ehrenfest chain on N + 1 members, Ornstein-Uhlenbeck in the limit of
  large N) whose members exchange weight through the jump generator ``W``.

Flux noise moves f01 and, the anharmonicity being flux-independent to first order, f12
by the same amount: level l shifts by l * delta_omega, for the white and the quasi-static
part alike. The parameters follow from Table S2 (config/README.md, "Decoherence"):
the echo removes the quasi-static part, so 1/T2echo = 1/(2 T1) + gamma_phi; the Ramsey
envelope exp(-t/(2 T1) - gamma_phi t - sigma^2 t^2 / 2) falls to 1/e at T2Ramsey.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from math import comb
from typing import TYPE_CHECKING

import numpy as np

from wahwah.physics.device import Transmon

if TYPE_CHECKING:  # annotations only: QuTiP is imported where it is used
    import qutip

NS_PER_US = 1e3


class NoiseModelError(ValueError):
    """Table S2's times admit no non-negative dephasing parameters."""


@dataclass(frozen=True)
class Noise:
    """Noise of one transmon: T1s in ns, white dephasing gamma_phi in 1/ns, low-frequency sigma in rad/ns.

    tau_c_ns: correlation time of the low-frequency part (None: quasi-static).
    """

    T1_ns: float
    T1_21_ns: float
    gamma_phi: float
    sigma: float
    tau_c_ns: float | None = None  # None: quasi-static

    def as_dict(self) -> dict:
        return asdict(self)


def noise_from_table(t: Transmon) -> Noise:
    """Noise parameters reproducing T1, T1_21, T2echo and T2Ramsey of ``t`` (Table S2).

    gamma_phi = 1/T2echo - 1/(2 T1); sigma from the Ramsey envelope's 1/e time:
    sigma^2 T2R^2 / 2 = 1 - T2R (1/(2 T1) + gamma_phi). Raises NoiseModelError where either
    would be negative (T2echo > 2 T1, or T2Ramsey > T2echo).
    """
    t1, t2r, t2e = (NS_PER_US * x for x in (t.T1_us, t.T2_ramsey_us, t.T2_echo_us))
    gamma = 1.0 / t2e - 1.0 / (2.0 * t1)
    rest = 1.0 - t2r * (1.0 / (2.0 * t1) + gamma)
    if gamma < 0 or rest < 0:
        raise NoiseModelError(f"{t.name}: T2echo = {t.T2_echo_us} us and T2Ramsey = {t.T2_ramsey_us} us "
                              f"need T2Ramsey <= T2echo <= 2 T1 = {2 * t.T1_us} us")
    return Noise(t1, NS_PER_US * t.T1_21_us, gamma, float(np.sqrt(2.0 * rest)) / t2r)


def ou_exponents(t_ns: float, tau_c_ns: float) -> tuple[float, float]:
    """Ramsey and echo dephasing exponents per sigma^2 of Ornstein-Uhlenbeck noise (ns^2).

    chi_R = tau^2 (t/tau - 1 + e^{-t/tau}), chi_E = tau^2 (t/tau - 3 + 4 e^{-t/2tau} - e^{-t/tau}).
    """
    x = t_ns / tau_c_ns
    return (tau_c_ns**2 * (x - 1 + np.exp(-x)), tau_c_ns**2 * (x - 3 + 4 * np.exp(-x / 2) - np.exp(-x)))


def correlated_noise_from_table(t: Transmon, tau_c_us: float) -> Noise:
    """Noise with a low-frequency part of correlation time tau_c reproducing Table S2.

    Coherence exp(-t/(2 T1) - gamma_phi t - sigma^2 chi(t)) is 1/e at T2Ramsey (chi_R) and at
    T2echo (chi_E): linear in (gamma_phi, sigma^2). Raises NoiseModelError if either is negative.
    """
    t1, t2r, t2e, tau = (NS_PER_US * x for x in (t.T1_us, t.T2_ramsey_us, t.T2_echo_us, tau_c_us))
    a = np.array([[t2r, ou_exponents(t2r, tau)[0]], [t2e, ou_exponents(t2e, tau)[1]]])
    gamma, s2 = np.linalg.solve(a, [1 - t2r / (2 * t1), 1 - t2e / (2 * t1)])
    if gamma < 0 or s2 < 0:
        raise NoiseModelError(f"{t.name}: no non-negative (gamma_phi, sigma) reproduce Table S2 with "
                              f"tau_c = {tau_c_us} us (gamma_phi = {gamma:.3g}/ns, sigma^2 = {s2:.3g}); "
                              "choose a longer correlation time")
    return Noise(t1, NS_PER_US * t.T1_21_us, float(gamma), float(np.sqrt(s2)), tau)


def telegraph_ensemble(sigma: float, tau_c_ns: float, states: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(detunings rad/ns, weights, jump generator W) of N = states - 1 telegraph fluctuators.

    Each fluctuator is +-a, a = sigma / sqrt(N), and flips at rate 1/(2 tau_c), so the sum
    has variance sigma^2 and correlation sigma^2 exp(-t/tau_c). Member j (j fluctuators up)
    has detuning a (2j - N) and weight C(N, j) / 2^N; W[i, j] is the rate j -> i (columns
    sum to 0, W @ weights = 0).
    """
    n = states - 1
    j = np.arange(states)
    a, r = sigma / np.sqrt(n), 1.0 / (2.0 * tau_c_ns)
    weights = np.array([comb(n, int(k)) for k in j], dtype=float) / 2.0**n
    w = np.zeros((states, states))
    w[j[1:], j[:-1]] = (n - j[:-1]) * r  # up
    w[j[:-1], j[1:]] = j[1:] * r  # down
    w -= np.diag(w.sum(axis=0))
    return a * (2 * j - n), weights, w


def gaussian_tphi_us(t: Transmon) -> float:
    """T_phi of the supplement's F2 = exp(-t/(2 T1)) exp(-t^2/T_phi^2), in us.

    Its 1/e time is T2Ramsey: T2R/(2 T1) + T2R^2/T_phi^2 = 1.
    """
    return t.T2_ramsey_us / np.sqrt(1.0 - t.T2_ramsey_us / (2.0 * t.T1_us))


def collapse_operators(noise: Noise, levels: int) -> list[qutip.Qobj]:
    """Lindblad operators of one transmon truncated at ``levels`` (rates in 1/ns).

    Relaxation l -> l-1 for l = 1, 2 with 1/T1 and 1/T1_21; higher levels (if kept)
    relax with the harmonic scaling l/T1. Dephasing sqrt(2 gamma_phi) n.
    """
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it
    return [qutip.Qobj(c) for c in collapse_matrices(noise, levels)]


def collapse_matrices(noise: Noise, levels: int) -> list[np.ndarray]:
    """:func:`collapse_operators` as numpy arrays (levels x levels)."""
    ops = []
    for l in range(1, levels):
        rate = {1: 1.0 / noise.T1_ns, 2: 1.0 / noise.T1_21_ns}.get(l, l / noise.T1_ns)
        c = np.zeros((levels, levels), dtype=complex)
        c[l - 1, l] = np.sqrt(rate)
        ops.append(c)
    if noise.gamma_phi > 0:
        ops.append(np.sqrt(2.0 * noise.gamma_phi) * np.diag(np.arange(levels)).astype(complex))
    return ops


def quadrature_error(nodes: int, a_max: float) -> float:
    """Largest error of the ``nodes``-point rule for E[cos(x a)] = exp(-a^2/2), x ~ N(0, 1), a <= a_max."""
    x, w = np.polynomial.hermite.hermgauss(nodes)
    a = np.linspace(0.0, a_max, 400)
    approx = np.cos(np.sqrt(2.0) * np.outer(a, x)) @ w / np.sqrt(np.pi)
    return float(np.max(np.abs(approx - np.exp(-a**2 / 2))))


def nodes_needed(sigma: float, t_max_ns: float, tol: float, most: int = 80) -> int:
    """Fewest Gauss-Hermite nodes whose dephasing factor is within ``tol`` up to ``t_max_ns``.

    A finite rule revives the coherence at sigma t of order sqrt(nodes); this keeps the
    revival below ``tol`` over the longest sequence simulated.
    """
    if sigma == 0.0:
        return 1
    for nodes in range(1, most + 1):
        if quadrature_error(nodes, sigma * t_max_ns) <= tol:
            return nodes
    raise NoiseModelError(f"more than {most} nodes needed for sigma*t = {sigma * t_max_ns:.3g}")


def ensemble(sigma: float, nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """Quasi-static detunings (rad/ns) and weights (sum 1): Gauss-Hermite for N(0, sigma^2).

    Exact for polynomials of degree < 2 nodes in delta_omega; sigma = 0 gives one member.
    """
    if sigma == 0.0:
        return np.zeros(1), np.ones(1)
    x, w = np.polynomial.hermite.hermgauss(nodes)
    return np.sqrt(2.0) * sigma * x, w / np.sqrt(np.pi)
