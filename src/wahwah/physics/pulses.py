"""DRAG and Wah-Wah envelopes, Eqs. (1)-(2) of the paper.

Omega_I(t) = A * g(t) * [1 - Am cos(wm (t - tg/2))],  Omega_Q(t) = beta * dOmega_I/dt,
g a Gaussian of width sigma centred at tg/2 and truncated to [0, tg]. Amplitudes in
rad/ns, times in ns, fm in MHz (wm = 2*pi*fm). DRAG is Am = 0. Beyond the paper, :class:`MultiShape` has
one modulation per protected spectator, 1 - sum_j Am_j cos(wm_j (t - tg/2)).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

THETAS = {"pi": np.pi, "pi/2": np.pi / 2}
MHZ_PER_RAD_NS = 1e3 / (2 * np.pi)  # Omega / 2pi in MHz per rad/ns


def modulated_gaussian(t: np.ndarray, tg_ns: float, sigma_ns: float, edge_offset: bool, modulations,
                       beta_ns: float) -> tuple[np.ndarray, np.ndarray]:
    """(Omega_I, Omega_Q) for A = 1 at times t (ns): g(t) [1 - sum_j A_j cos(w_j (t - tg/2))] and beta times its
    derivative; ``modulations``: pairs (A_j, w_j in rad/ns); zero outside [0, tg]."""
    t = np.asarray(t, dtype=float)
    x = t - 0.5 * tg_ns
    s2 = sigma_ns**2
    g = np.exp(-(x**2) / (2 * s2))
    g0 = np.exp(-((0.5 * tg_ns) ** 2) / (2 * s2)) if edge_offset else 0.0
    m, dm = 1.0, 0.0
    for am, wm in modulations:
        m = m - am * np.cos(wm * x)
        dm = dm + am * wm * np.sin(wm * x)
    inside = (t >= 0.0) & (t <= tg_ns)
    omega_i = np.where(inside, (g - g0) * m, 0.0)
    d_omega_i = np.where(inside, -x / s2 * g * m + (g - g0) * dm, 0.0)
    return omega_i, beta_ns * d_omega_i


class _Gaussian:
    """What Shape and MultiShape share: width, beta, in-phase area (fields tg_ns, sigma_ns, beta_ns)."""

    @property
    def sigma(self) -> float:
        return self.tg_ns / 4.0 if self.sigma_ns is None else self.sigma_ns

    def with_beta(self, beta_ns: float):
        return replace(self, beta_ns=beta_ns)

    def area(self) -> float:
        """Integral of the unit in-phase envelope over [0, tg], ns."""
        from scipy.integrate import quad  # imported where used: scipy.integrate costs 0.4 s per process

        return quad(lambda t: float(self.unit_envelopes(np.array([t]))[0][0]), 0.0, self.tg_ns,
                    limit=200, epsabs=1e-13, epsrel=1e-12)[0]


@dataclass(frozen=True)
class Shape(_Gaussian):
    """Envelope shape without amplitude: gate time, width, sideband modulation, DRAG beta.

    sigma_ns None means tg/4. edge_offset subtracts the Gaussian's value at t = 0.
    """

    tg_ns: float
    Am: float = 0.0
    fm_MHz: float = 0.0
    beta_ns: float = 0.0
    sigma_ns: float | None = None
    edge_offset: bool = False

    @property
    def wm(self) -> float:
        """Modulation angular frequency, rad/ns."""
        return 2.0 * np.pi * self.fm_MHz * 1e-3

    def unit_envelopes(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Omega_I, Omega_Q) for A = 1 at times t (ns); zero outside [0, tg]."""
        return modulated_gaussian(t, self.tg_ns, self.sigma, self.edge_offset, [(self.Am, self.wm)], self.beta_ns)


@dataclass(frozen=True)
class MultiShape(_Gaussian):
    """A Wah-Wah shape with one modulation per protected spectator (beyond the paper):

    Omega_I = A g(t) [1 - sum_j A_m,j cos(2 pi f_m,j (t - tg/2))], Omega_Q = beta dOmega_I/dt. ``modulations``:
    pairs (A_m,j, f_m,j in MHz). One modulation is :class:`Shape`; none is DRAG.
    """

    tg_ns: float
    modulations: tuple = ()
    beta_ns: float = 0.0
    sigma_ns: float | None = None
    edge_offset: bool = False

    def unit_envelopes(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Omega_I, Omega_Q) for A = 1 at times t (ns); zero outside [0, tg]."""
        mods = [(float(a), 2.0 * np.pi * float(f) * 1e-3) for a, f in self.modulations]
        return modulated_gaussian(t, self.tg_ns, self.sigma, self.edge_offset, mods, self.beta_ns)


def area_amplitude(shape: Shape, theta: float, lambda1: float) -> float:
    """Area-preserving first estimate of A_theta (rad/ns): lambda1 * A * area = theta.

    For Eq. (1) with tg = 4 sigma this is the supplement's DRAG amplitude times
    I_DRAG / (I_DRAG - Am I_WW). Raises ValueError when the area is not positive.
    """
    area = shape.area()
    if not has_area(area, shape.tg_ns):
        raise ValueError(f"in-phase envelope has no positive area (Am={shape.Am}, fm={shape.fm_MHz} MHz)")
    return theta / (lambda1 * area)


def has_area(area, tg_ns: float):
    """Whether an in-phase area (ns) is positive enough to give a finite A_theta."""
    return np.asarray(area) > 1e-9 * tg_ns


def rotate(omega_i: np.ndarray, omega_q: np.ndarray, phase_rad: float):
    """Quadratures of the envelope with drive phase phi: (I + iQ) * exp(i phi)."""
    c, s = np.cos(phase_rad), np.sin(phase_rad)
    return omega_i * c - omega_q * s, omega_i * s + omega_q * c


def zero_order_hold(t_ns, rate_GSps: float) -> np.ndarray:
    """Time (ns) of the sample an AWG clocked at ``rate_GSps`` plays at t: sample k = floor(t rate), held over
    [k, k + 1) / rate and taken at its midpoint (k + 1/2) / rate as in :func:`sampled_waveform`.

    ``envelope(zero_order_hold(t, rate))`` is the envelope as played (zero-order hold).
    """
    return (np.floor(np.asarray(t_ns, float) * rate_GSps) + 0.5) / rate_GSps


def sampled_waveform(shape: Shape, amplitude: float, rate_GSps: float, phase_rad: float = 0.0) -> pd.DataFrame:
    """(I, Q) samples on a clock of ``rate_GSps``, sample k at t = (k + 1/2)/rate.

    Columns t_ns, I_MHz, Q_MHz (Omega / 2pi in MHz).
    """
    n = int(round(shape.tg_ns * rate_GSps))
    t = (np.arange(n) + 0.5) / rate_GSps
    omega_i, omega_q = shape.unit_envelopes(t)
    omega_i, omega_q = rotate(amplitude * omega_i, amplitude * omega_q, phase_rad)
    return pd.DataFrame({"t_ns": t, "I_MHz": omega_i * MHZ_PER_RAD_NS, "Q_MHz": omega_q * MHZ_PER_RAD_NS})


@dataclass(frozen=True)
class HeldSamples:
    """A waveform as an AWG plays it: sample k (rad/ns) held over [k, k + 1) / rate; behaves as a unit Shape."""

    rate_GSps: float
    omega_i: np.ndarray
    omega_q: np.ndarray

    @classmethod
    def from_waveform(cls, frame: pd.DataFrame, rate_GSps: float) -> "HeldSamples":
        """The samples of a :func:`sampled_waveform` frame (columns I_MHz, Q_MHz)."""
        return cls(rate_GSps, frame["I_MHz"].to_numpy() / MHZ_PER_RAD_NS, frame["Q_MHz"].to_numpy() / MHZ_PER_RAD_NS)

    @property
    def tg_ns(self) -> float:
        return len(self.omega_i) / self.rate_GSps

    def unit_envelopes(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Omega_I, Omega_Q) held at times t (ns); zero outside the samples."""
        k = np.floor(np.asarray(t, float) * self.rate_GSps).astype(int)
        inside = (k >= 0) & (k < len(self.omega_i))
        k = np.clip(k, 0, len(self.omega_i) - 1)
        return np.where(inside, self.omega_i[k], 0.0), np.where(inside, self.omega_q[k], 0.0)
