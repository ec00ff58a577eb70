"""Jointly optimised simultaneous pulses of a pair: both sine series optimised together under both fields.

Each transmon k of the pair (a, b) plays its own sine-series pulse (:class:`wahwah.control.optimal.SineSeries`,
k = 1..K per quadrature) while the other's pulse plays at once; in k's own frame (RWA) the other carrier's field
is z_o(t) = (I_o + i Q_o)(t) exp(i (psi + (w_k - w_o) t)), psi the relative phase of the carriers (a sequence
sees every psi). Objective: log of the mean over ``phases`` uniform psi of E_a(psi) + E_b(psi), E the gate error
of k up to a virtual Z (leakage included, :func:`wahwah.control.gates.gate_errors`), plus ``alone_weight`` times
the errors of each pulse played alone (as RB plays it where the other sequence idles); continuous pulses on the
fourth-order Magnus steps of ``dt_ns``. Exact gradients from :func:`wahwah.control.optimal.propagate_with_adjoint`:
its generator h0 / 2 + a hx + b hy takes a per-exponential h0 (broadcast), so the fields of the other carrier
(or of the own one) enter h0 while the gradient is taken with respect to the own (or the other) carrier's
exponent amplitudes; the chain rule maps those to the coefficients. Coefficients bounded by max_amplitude
(L-BFGS-B box). Time in ns, amplitudes in rad/ns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from wahwah.control.optimal import (FLOOR, SineSeries, exponent_weights, gate_error_adjoint, propagate_with_adjoint,
                                    sine_basis)
from wahwah.physics.device import TWO_PI, Device
from wahwah.physics.model import ladder_terms
from wahwah.physics.propagate import node_times


@dataclass(frozen=True)
class _Ops:
    """propagate_with_adjoint's operator interface with a per-exponential h0 (E, d, d)."""

    h0: np.ndarray
    hx: np.ndarray
    hy: np.ndarray
    levels: int


@dataclass
class JointObjective:
    """The objective over x = c / max_amplitude, c = (c_a (2, K), c_b (2, K)), and its exact gradient."""

    device: Device
    pair: tuple[str, str]
    theta: float
    tg_ns: float
    K: int
    levels: int
    dt_ns: float
    phases: int
    max_amplitude: float
    alone_weight: float = 0.0

    def __post_init__(self):
        times, self.h = node_times(self.tg_ns, self.dt_ns)  # (2, n)
        s = sine_basis(self.tg_ns, self.K, times)  # (K, 2, n)
        self.basis = exponent_weights(s)  # (K, E)
        self.psi = TWO_PI * np.arange(self.phases) / self.phases
        self.ops = {}
        for i, k in enumerate(self.pair):
            o = self.pair[1 - i]
            offset = TWO_PI * (self.device.carrier_GHz(k) - self.device.carrier_GHz(o))
            angle = self.psi[:, None, None] + offset * times[None]  # (P, 2, n)
            # exponent amplitudes of the other field per coefficient: Re z = sum c_I s cos - c_Q s sin, Im z likewise
            cos = exponent_weights(np.cos(angle)[:, None] * s[None])
            sin = exponent_weights(np.sin(angle)[:, None] * s[None])
            self.ops[k] = {"h0": np.diag(self.device.frame_energies(k, k, self.levels)).astype(complex),
                           "own": ladder_terms(self.device.lambdas(k, k, self.levels)),
                           "other": ladder_terms(self.device.lambdas(o, k, self.levels)), "cos": cos, "sin": sin}

    def coefficients(self, x: np.ndarray) -> dict[str, np.ndarray]:
        c = self.max_amplitude * np.reshape(x, (2, 2, self.K))
        return {k: c[i] for i, k in enumerate(self.pair)}

    def pulses(self, x: np.ndarray) -> dict[str, SineSeries]:
        return {k: SineSeries(self.tg_ns, c) for k, c in self.coefficients(x).items()}

    def errors(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """Gate error (up to a virtual Z) of each transmon at each relative phase (P,)."""
        return {k: np.array([self._run(k, c, p)[0] for p in range(self.phases)])
                for k, c in self._roles(x).items()}

    def alone_errors(self, x: np.ndarray) -> dict[str, float]:
        """Gate error of each transmon's pulse played without the other's."""
        return {k: self._run(k, (c[0], 0.0 * c[1]), 0)[0] for k, c in self._roles(x).items()}

    def _roles(self, x):
        c = self.coefficients(x)
        return {k: (c[k], c[self.pair[1 - i]]) for i, k in enumerate(self.pair)}

    def _run(self, k, c, p, grad: bool = False, other_grad: bool = True):
        """(error, d error / d own c (2, K), d error / d other c (2, K) or None) of transmon k at phase index p."""
        own, other = c
        ops = self.ops[k]
        (hx, hy), (ox, oy) = ops["own"], ops["other"]
        a, b = own[0] @ self.basis, own[1] @ self.basis  # (E,)
        cos, sin = ops["cos"][p], ops["sin"][p]  # (K, E)
        ra, rb = other[0] @ cos - other[1] @ sin, other[0] @ sin + other[1] @ cos
        fixed = ops["h0"] + 2 * (ra[:, None, None] * ox + rb[:, None, None] * oy)
        u, back = propagate_with_adjoint(_Ops(fixed, hx, hy, self.levels), a, b, self.h)
        error, w = gate_error_adjoint(u, self.theta)
        if not grad:
            return error, None, None
        ga, gb = back(w)
        d_own = np.stack([self.basis @ ga, self.basis @ gb])
        if not other_grad:
            return error, d_own, None
        _, back_o = propagate_with_adjoint(_Ops(ops["h0"] + 2 * (a[:, None, None] * hx + b[:, None, None] * hy),
                                                ox, oy, self.levels), ra, rb, self.h)
        gra, grb = back_o(w)
        d_other = np.stack([cos @ gra + sin @ grb, -sin @ gra + cos @ grb])
        return error, d_own, d_other

    def __call__(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        total, grad = 0.0, np.zeros((2, 2, self.K))
        for i, (k, c) in enumerate(self._roles(x).items()):
            for p in range(self.phases):
                e, d_own, d_other = self._run(k, c, p, grad=True)
                total += e / self.phases
                grad[i] += d_own / self.phases
                grad[1 - i] += d_other / self.phases
            if self.alone_weight:
                e, d_own, _ = self._run(k, (c[0], 0.0 * c[1]), 0, grad=True, other_grad=False)
                total += self.alone_weight * e
                grad[i] += self.alone_weight * d_own
        value = total + FLOOR
        return float(np.log(value)), self.max_amplitude * grad.ravel() / value

    def project(self, pulses: dict) -> np.ndarray:
        """x of the least-squares fit of ``pulses`` (transmon -> (shape, amplitude)) at the Magnus nodes."""
        times, _ = node_times(self.tg_ns, self.dt_ns)
        s = sine_basis(self.tg_ns, self.K, times).reshape(self.K, -1).T
        out = []
        for k in self.pair:
            shape, amplitude = pulses[k]
            out += [np.linalg.lstsq(s, amplitude * np.ravel(e), rcond=None)[0] for e in shape.unit_envelopes(times)]
        return np.clip(np.concatenate(out) / self.max_amplitude, -1, 1)


@dataclass(frozen=True)
class JointPulses:
    """The optimised pair: transmon -> SineSeries (amplitude 1); per transmon the mean and worst error over the
    objective's phases, the start's mean, and the error played alone."""

    pulses: dict
    mean_error: dict
    worst_error: dict
    start_mean_error: dict
    alone_error: dict
    iterations: int


def optimise_joint(device: Device, pair: tuple[str, str], theta: float, tg_ns: float, start: dict, settings: dict,
                   levels: int, dt_ns: float) -> JointPulses:
    """L-BFGS-B of :class:`JointObjective` from ``start`` (transmon -> (shape, amplitude)).

    ``settings``: basis (K), max_amplitude_MHz, phases (relative phases of the mean), alone_weight, max_iterations.
    """
    objective = JointObjective(device, pair, theta, tg_ns, settings["basis"], levels, dt_ns, settings["phases"],
                               settings["max_amplitude_MHz"] * TWO_PI * 1e-3, settings["alone_weight"])
    x0 = objective.project(start)
    res = minimize(objective, x0, jac=True, method="L-BFGS-B", bounds=[(-1.0, 1.0)] * len(x0),
                   options={"maxiter": settings["max_iterations"], "ftol": 1e-15, "gtol": 1e-12})
    final, first = objective.errors(res.x), objective.errors(x0)
    return JointPulses(objective.pulses(res.x), {k: float(v.mean()) for k, v in final.items()},
                       {k: float(v.max()) for k, v in final.items()}, {k: float(v.mean()) for k, v in first.items()},
                       objective.alone_errors(res.x), int(res.nit))

