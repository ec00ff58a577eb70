"""What an arbitrary-waveform generator (AWG) plays of an analytic envelope.

The analytic (I, Q) envelope is sampled on the AWG clock (sample k at t = (k + 1/2) / rate,
the samples of ``results/waveforms/``, :func:`wahwah.physics.pulses.sampled_waveform`);
each sample is quantised to ``bits`` over +- ``full_scale_MHz`` (the DAC's codes act on the
samples, before the analog chain), held for one clock period (zero-order hold, ZOH) and
smoothed by a low-pass filter of 3 dB bandwidth f_3dB:

* ``first_order``: RC, y' = (x - y) / tau, tau = 1 / (2 pi f_3dB); step response 1 - exp(-t / tau);
* ``gaussian``: |H(f)| = exp(-f^2 / (2 s_f^2)), f_3dB = s_f sqrt(ln 2), impulse response a
  Gaussian of width s_t = 1 / (2 pi s_f) centred on zero (linear phase, its delay compensated);
  step response Phi(t / s_t).

The played envelope at any time t is exactly sum_k x_k [s(t - t_k) - s(t - t_k - 1/rate)]
(s the step response, t_k = k / rate the start of sample k), so it is evaluated straight on
the Magnus nodes of the propagators. Times ns, Omega in rad/ns, frequencies MHz.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr

from wahwah.physics.propagate import n_steps, node_times
from wahwah.physics.pulses import MHZ_PER_RAD_NS, Shape, sampled_waveform

FILTERS = ("first_order", "gaussian")


@dataclass(frozen=True)
class AWG:
    """AWG settings: clock (GS/s), low-pass (None: none), DAC bits (None: exact), full scale (None: per pulse)."""

    sample_rate_GSps: float
    filter: str = "first_order"
    bandwidth_MHz: float | None = None
    bits: int | None = None
    full_scale_MHz: float | None = None  # None: the largest |I| or |Q| sample of the pulse being played

    def __post_init__(self):
        if self.filter not in FILTERS:
            raise ValueError(f"filter {self.filter!r}; allowed: {', '.join(FILTERS)}")
        if self.bandwidth_MHz is not None and not self.bandwidth_MHz > 0:
            raise ValueError(f"bandwidth_MHz {self.bandwidth_MHz}; allowed: > 0 or None")
        if self.bits is not None and self.bits < 2:
            raise ValueError(f"bits {self.bits}; allowed: an integer >= 2 or None")


def lsb(bits: int, full_scale: float) -> float:
    """Quantisation step of a signed ``bits``-bit DAC whose codes +-(2^(bits-1) - 1) reach +-full_scale."""
    return full_scale / (2 ** (bits - 1) - 1)


def quantise(x: np.ndarray, bits: int, full_scale: float) -> np.ndarray:
    """``x`` rounded to the nearest DAC code (error <= LSB / 2 within +-full_scale, clipped beyond)."""
    top = 2 ** (bits - 1) - 1
    step = lsb(bits, full_scale)
    return np.clip(np.round(np.asarray(x, float) / step), -top, top) * step


def step_response(t: np.ndarray, filter: str, bandwidth_MHz: float | None) -> np.ndarray:
    """Response at t (ns) to a unit step at t = 0: the filter's, or the step itself without a filter."""
    t = np.asarray(t, float)
    if bandwidth_MHz is None:
        return (t > 0).astype(float)
    f = 1e-3 * bandwidth_MHz  # GHz
    if filter == "first_order":
        tau = 1.0 / (2 * np.pi * f)
        return np.where(t > 0, -np.expm1(-np.maximum(t, 0.0) / tau), 0.0)
    s_t = np.sqrt(np.log(2.0)) / (2 * np.pi * f)
    return ndtr(t / s_t)


def samples(shape: Shape, amplitude: float, awg: AWG) -> np.ndarray:
    """(I, Q) samples (2, n) in rad/ns of the pulse (A = ``amplitude`` rad/ns), quantised if ``awg.bits``."""
    wave = sampled_waveform(shape, amplitude, awg.sample_rate_GSps)
    x = wave[["I_MHz", "Q_MHz"]].to_numpy().T / MHZ_PER_RAD_NS
    if awg.bits is None:
        return x
    full = np.max(np.abs(x)) if awg.full_scale_MHz is None else awg.full_scale_MHz / MHZ_PER_RAD_NS
    return quantise(x, awg.bits, full)


def played(x: np.ndarray, awg: AWG, t: np.ndarray) -> np.ndarray:
    """The held and filtered samples ``x`` (2, n) at times ``t`` (any shape): (2, *t.shape), rad/ns."""
    t = np.asarray(t, float)
    starts = np.arange(x.shape[1]) / awg.sample_rate_GSps
    lag = t.reshape(-1, 1) - starts[None, :]
    kernel = (step_response(lag, awg.filter, awg.bandwidth_MHz)
              - step_response(lag - 1.0 / awg.sample_rate_GSps, awg.filter, awg.bandwidth_MHz))
    return (x @ kernel.T).reshape(2, *t.shape)


def node_envelopes(shape: Shape, amplitude: float, awg: AWG | None, window_ns: float,
                   dt_ns: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(Omega_I, Omega_Q) (2, n) at the Magnus nodes of [0, window_ns], and the step h (ns).

    ``awg`` None: the analytic envelope (zero after t_g); else what the AWG plays.
    """
    times, h = node_times(window_ns, dt_ns)
    if awg is None:
        omega_i, omega_q = shape.unit_envelopes(times)
        return amplitude * omega_i, amplitude * omega_q, h
    omega_i, omega_q = played(samples(shape, amplitude, awg), awg, times)
    return omega_i, omega_q, h


@dataclass(frozen=True)
class Distorted:
    """``shape`` as the line plays it: sampled on ``awg``'s clock, held, low-pass filtered (:func:`played`).

    Behaves as a unit Shape over [0, window_ns] (default: t_g; the filter's tail beyond is cut).
    """

    shape: Shape
    awg: AWG
    window_ns: float | None = None

    @property
    def tg_ns(self) -> float:
        return self.shape.tg_ns if self.window_ns is None else self.window_ns

    def unit_envelopes(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        oi, oq = played(samples(self.shape, 1.0, self.awg), self.awg, t)
        return oi, oq


TAIL_TIME_CONSTANTS = 10.0  # the tail kept: 10 tau (first order, 5e-5 of the last level), 10 s_t (gaussian)


def tail_ns(line: AWG, tg_ns: float, dt_ns: float) -> float:
    """How long (ns) the filter's response after a pulse of ``tg_ns`` is followed: TAIL_TIME_CONSTANTS time
    constants, rounded up to whole Magnus steps of the pulse (t_g / n_steps(t_g, dt)), so the steps over [0, t_g]
    are those without the line."""
    if line.bandwidth_MHz is None:
        return 0.0
    f = 1e-3 * line.bandwidth_MHz
    tau = 1.0 / (2 * np.pi * f) if line.filter == "first_order" else np.sqrt(np.log(2.0)) / (2 * np.pi * f)
    h = tg_ns / n_steps(tg_ns, dt_ns)
    return float(np.ceil(TAIL_TIME_CONSTANTS * tau / h - 1e-9) * h)


def on_line(shape, line: AWG | None, dt_ns: float):
    """The pulse a transmon sees through the drive ``line``: ``shape`` itself for None, else :class:`Distorted`
    over t_g plus the filter's tail (:func:`tail_ns`; ``dt_ns`` the Magnus step). Its propagator is taken back to
    t_g by the inverse free evolution over the tail (the buffer after the pulse plays the tail: exact while the
    tail fits in it; beyond, the tail is played before the next pulse instead of under it)."""
    return shape if line is None else Distorted(shape, line, shape.tg_ns + tail_ns(line, shape.tg_ns, dt_ns))
