"""Optimal Q_a pulses: a sine series per quadrature, exact (GRAPE) gradients, multi-start L-BFGS-B.

Omega_I(t) = sum_k c_Ik sin(k pi t / t_g), Omega_Q likewise, k = 1..K (rad/ns): zero at both
edges, no frequency above K / (2 t_g). The pulse is optimised as the AWG plays it: the series
sampled at the clock's sample midpoints and held (:func:`wahwah.physics.pulses.zero_order_hold`),
propagated by the engine's fourth-order Magnus steps aligned to the samples (exact for a held
pulse), on the landscape panel's two operators (Q_a under its carrier: the gate; Q_b under
Q_a's carrier: the leakage of the 4-pulse train). ``rate_GSps=None`` takes the continuous
series on the panel's own steps instead (the sesolve cross-check).

Objective: log(E + w S_q + pen + 1e-15), E the gate error up to a virtual Z
(:func:`wahwah.control.gates.gate_errors`), S_q = (mean_phi P2b^q)^(1/q) a smooth surrogate of the max
over the panel's phases of the train's final P2b (:func:`wahwah.control.landscape.train_leakage`;
S_q <= max, -> max as q grows; the true max is reported), pen = 10 sum_samples
max(0, |Omega|^2 / A_max^2 - 1)^2 a smooth penalty on the played samples above the bound (a
soft bound: the true peak is reported). A robust design (``robust_MHz`` D > 0) takes S_q over the phases
and ``robust_points`` delta offsets spanning [-D, +D] together (Q_b's f12 moved, f01 kept:
:func:`wahwah.control.landscape.shifted_panel`; Q_a's gate does not move), a smooth max of the worst
case; its worst case is reported on :data:`REPORT_POINTS` offsets. Gradients are exact: each Magnus step is two
exponentials exp(-i h G), G = h0 / 2 + a hx + b hy linear in the node amplitudes,
differentiated through the eigendecomposition of G (Daleckii-Krein divided differences) and
accumulated by forward and backward products (GRAPE).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from wahwah.control.gates import gate_errors
from wahwah.control.landscape import INITIAL_STATES, Panel, delta_offsets, shifted_panel, train_leakage
from wahwah.physics.batched import fast_propagators
from wahwah.physics.model import DrivenTransmon
from wahwah.physics.propagate import _A1, _A2, embed, held_step_ns, node_times, phase_rotation
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples, sampled_waveform, zero_order_hold

PENALTY = 10.0  # weight of the amplitude penalty (per sample, in units of (|Omega|^2 / A_max^2 - 1)^2)
FLOOR = 1e-15  # added to the objective inside its log: the rounding level of a gate error
REPORT_POINTS = 21  # delta offsets spanning [-D, +D] on which a worst case is reported


def sine_basis(tg_ns: float, K: int, t_ns) -> np.ndarray:
    """sin(k pi t / t_g), k = 1..K, at times t (ns): (K, *t.shape); zero outside [0, t_g]."""
    t = np.asarray(t_ns, float)
    k = np.arange(1, K + 1).reshape((K,) + (1,) * t.ndim)
    return np.where((t >= 0) & (t <= tg_ns), np.sin(k * np.pi * t / tg_ns), 0.0)


def exponent_weights(values: np.ndarray) -> np.ndarray:
    """Node values (..., 2, n) -> amplitudes (..., 2n) of the Magnus exponentials in time order ((A2, A1) then
    (A1, A2) per step)."""
    first = _A2 * values[..., 0, :] + _A1 * values[..., 1, :]
    second = _A1 * values[..., 0, :] + _A2 * values[..., 1, :]
    return np.stack([first, second], axis=-1).reshape(values.shape[:-2] + (-1,))


@dataclass(frozen=True)
class SineSeries:
    """A pulse of the basis: ``coefficients`` (2, K) of Omega_I and Omega_Q in rad/ns; behaves as a unit Shape."""

    tg_ns: float
    coefficients: np.ndarray

    def unit_envelopes(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Omega_I, Omega_Q) in rad/ns at times t (ns)."""
        s = sine_basis(self.tg_ns, self.coefficients.shape[1], t)
        out = np.tensordot(self.coefficients, s, axes=(1, 0))
        return out[0], out[1]


def node_grid(tg_ns: float, dt_ns: float, rate_GSps: float | None) -> tuple[np.ndarray, np.ndarray, float]:
    """(node times (2, n), times (2, n) at which the envelope is taken, step h) of a pulse as played.

    ``rate_GSps``: zero-order hold at that clock on steps aligned to its samples; None: continuous.
    """
    if rate_GSps is None:
        times, h = node_times(tg_ns, dt_ns)
        return times, times, h
    times, h = node_times(tg_ns, held_step_ns(tg_ns, dt_ns, rate_GSps))
    return times, zero_order_hold(times, rate_GSps), h


def quality(panel: Panel, pulse, amplitude: float = 1.0, rate_GSps: float | None = None,
            robust_MHz: float = 0.0) -> dict:
    """max over the panel's phases of the train's P2b, its phase, and the gate error of ``pulse`` (a Shape or
    :class:`SineSeries`) with ``amplitude`` (rad/ns), as played at ``rate_GSps`` (None: continuous); and the
    worst case of that max over delta +- ``robust_MHz`` (:data:`REPORT_POINTS` offsets and 0) with its offset."""
    _, at, h = node_grid(panel.tg_ns, panel.dt_ns, rate_GSps)
    wi, wq = (amplitude * np.asarray(e)[None] for e in pulse.unit_envelopes(at))

    def leakage(pan: Panel) -> np.ndarray:
        return train_leakage(pan, fast_propagators(pan.op_b, wi, wq, h))[0]

    p2 = leakage(panel)
    k = int(np.argmax(p2))
    offsets = delta_offsets(robust_MHz, REPORT_POINTS) if robust_MHz > 0 else []
    worst = max([(float(p2[k]), 0.0)] + [(float(leakage(shifted_panel(panel, o)).max()), float(o)) for o in offsets])
    u_a = fast_propagators(panel.op_a, wi, wq, h, qubit_block=True)
    return {"max_P2b": float(p2[k]), "phase_of_max_rad": float(panel.phases[k]),
            "gate_error": float(gate_errors(u_a, panel.theta)[0]), "worst_P2b": worst[0], "worst_offset_MHz": worst[1]}


def played(pulse, amplitude: float, rate_GSps: float) -> tuple[pd.DataFrame, HeldSamples]:
    """(samples :func:`wahwah.physics.pulses.sampled_waveform`, the pulse they play) of ``pulse`` with ``amplitude``."""
    wave = sampled_waveform(pulse, amplitude, rate_GSps)
    return wave, HeldSamples.from_waveform(wave, rate_GSps)


def peak_MHz(wave: pd.DataFrame) -> float:
    """Largest |Omega| / 2pi (MHz) of a waveform's samples."""
    return float(np.max(np.hypot(wave["I_MHz"], wave["Q_MHz"])))


# Exact gradients.

def propagate_with_adjoint(op: DrivenTransmon, a: np.ndarray, b: np.ndarray, h: float):
    """(U, backward) of the exponentials exp(-i h (h0 / 2 + a_j hx + b_j hy)), j = 0..M-1 in time order.

    ``backward(W)`` returns (df/da, df/db) (M,) of any real f with df = Re Tr(W^dagger dU).
    """
    g = 0.5 * op.h0 + a[:, None, None] * op.hx + b[:, None, None] * op.hy
    w, v = np.linalg.eigh(g)
    vh = np.swapaxes(v.conj(), -1, -2)
    ex = (v * np.exp(-1j * h * w)[:, None, :]) @ vh
    m, d = len(a), op.levels
    before = np.empty((m, d, d), complex)  # E_{j-1} ... E_0
    acc = np.eye(d, dtype=complex)
    for j in range(m):
        before[j] = acc
        acc = ex[j] @ acc

    def backward(W: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        after = np.empty((m, d, d), complex)  # (E_{M-1} ... E_{j+1})^dagger W
        q = W
        for j in range(m - 1, -1, -1):
            after[j] = q
            q = ex[j].conj().T @ q
        bt = vh @ after @ np.swapaxes(before.conj(), -1, -2) @ v
        mean, diff = w[:, :, None] + w[:, None, :], w[:, :, None] - w[:, None, :]
        phi = -1j * h * np.exp(-0.5j * h * mean) * np.sinc(h * diff / (2 * np.pi))  # (e_k - e_l) / (w_k - w_l)
        kernel = bt.conj() * phi
        return (np.real(np.sum(kernel * (vh @ op.hx @ v), axis=(1, 2))),
                np.real(np.sum(kernel * (vh @ op.hy @ v), axis=(1, 2))))

    return acc, backward


def gate_error_adjoint(u: np.ndarray, theta: float) -> tuple[float, np.ndarray]:
    """(gate error of ``u`` (d, d) up to a virtual Z, W with d(error) = Re Tr(W^dagger dU))."""
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    x, y = c * u[0, 0] + 1j * s * u[0, 1], c * u[1, 1] + 1j * s * u[1, 0]
    total = abs(x) + abs(y)
    xh, yh = (z / abs(z) if abs(z) > 0 else 0.0 for z in (x, y))
    W = np.zeros_like(u)
    W[:2, :2] = -u[:2, :2] / 3
    W[0, 0] -= total / 3 * c * xh
    W[0, 1] += total / 3 * 1j * s * xh
    W[1, 1] -= total / 3 * c * yh
    W[1, 0] += total / 3 * 1j * s * yh
    return float(gate_errors(u, theta)), W


def train_adjoint(panel: Panel, u: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """W of d(sum_p weights_p P2b_p) = Re Tr(W^dagger dU), P2b_p the final P2b of the panel's train at phase p.

    The states of :func:`train_leakage` (up to a diagonal phase), with the adjoint states carried back
    through the train.
    """
    op = panel.op_b
    rotate = phase_rotation(op.levels, -panel.phases)  # (P, d)
    step = rotate * np.exp(-1j * op.energies * panel.buffer_ns)
    x = rotate * embed(INITIAL_STATES["qb"], op.levels)
    inputs = []
    for k in range(panel.n_pulses):
        inputs.append(x)
        psi = x @ u.T
        x = psi * step
    lam = np.zeros_like(psi)
    lam[:, 2] = weights * psi[:, 2]
    W = np.zeros_like(u)
    for k in range(panel.n_pulses - 1, -1, -1):
        W += 2 * lam.T @ inputs[k].conj()
        lam = step.conj() * (lam @ u.conj())
    return W


def smooth_max(p: np.ndarray, power: float) -> tuple[float, np.ndarray]:
    """((mean p^q)^(1/q), its gradient) of p >= 0, q = ``power``: <= max p, within n^(-1/q) of it."""
    top = float(np.max(p))
    if top <= 0:
        return 0.0, np.zeros_like(p)
    r = p / top
    mean = float(np.mean(r**power))
    return top * mean ** (1 / power), mean ** (1 / power - 1) * r ** (power - 1) / len(p)


@dataclass
class Objective:
    """The objective of :mod:`wahwah.control.optimal` over x = c / A_max (2K,), with its exact gradient.

    ``offsets_MHz``: the delta offsets (MHz) of the leakage term (one smooth max over them and the phases).
    ``spectators``: further panels (the same drive, other spectators ``op_b``) whose trains join that smooth max:
    a pulse designed for several spectators' leakage together. ``spectator_error_weight`` w > 0 adds w times
    each spectator's qubit error after one pulse (gate error against the identity up to a virtual Z, leakage
    included; averaged over the offsets), the error a 0-1 neighbour suffers, which the train's P2 does not see.
    """

    panel: Panel
    K: int
    max_amplitude: float  # rad/ns
    leakage_weight: float
    power: float
    rate_GSps: float | None
    offsets_MHz: tuple = (0.0,)
    spectators: tuple = ()
    spectator_error_weight: float = 0.0

    def __post_init__(self):
        self._panels_b = [shifted_panel(p, o) for p in (self.panel, *self.spectators) for o in self.offsets_MHz]
        _, self._at, self.h = node_grid(self.panel.tg_ns, self.panel.dt_ns, self.rate_GSps)
        s = sine_basis(self.panel.tg_ns, self.K, self._at)  # (K, 2, n)
        self.steps = exponent_weights(s).T  # (2n, K): exponent coefficients in time order
        self._nodes = s.reshape(self.K, -1).T  # (2n, K): the envelope at the nodes
        tg = self.panel.tg_ns
        t = (np.arange(round(tg * self.rate_GSps)) + 0.5) / self.rate_GSps if self.rate_GSps else self._at.ravel()
        self.samples = sine_basis(tg, self.K, t).T  # (N, K): where the amplitude bound applies

    def pulse(self, x: np.ndarray) -> SineSeries:
        return SineSeries(self.panel.tg_ns, self.max_amplitude * np.reshape(x, (2, self.K)))

    def project(self, pulse, amplitude: float = 1.0) -> np.ndarray:
        """x of the least-squares fit of ``pulse`` (a Shape) at the nodes, as played."""
        return np.concatenate([np.linalg.lstsq(self._nodes, amplitude * np.ravel(e), rcond=None)[0]
                               for e in pulse.unit_envelopes(self._at)]) / self.max_amplitude

    def terms(self, x: np.ndarray) -> dict:
        """Value, gradient and parts (gate error, surrogate, penalty, max_P2b over the offsets and phases) at x."""
        c = self.max_amplitude * np.reshape(x, (2, self.K))
        a, b = self.steps @ c[0], self.steps @ c[1]
        u_a, back_a = propagate_with_adjoint(self.panel.op_a, a, b, self.h)
        error, w_a = gate_error_adjoint(u_a, self.panel.theta)
        ga, gb = back_a(w_a)
        runs = [(pan, *propagate_with_adjoint(pan.op_b, a, b, self.h)) for pan in self._panels_b]
        p2 = np.array([train_leakage(pan, u[None])[0] for pan, u, _ in runs])  # (offsets, phases)
        surrogate, weights = smooth_max(p2.ravel(), self.power)
        share, spectator_error = self.spectator_error_weight / len(self.offsets_MHz), 0.0
        for (pan, u, back_b), w in zip(runs, self.leakage_weight * weights.reshape(p2.shape)):
            adjoint = train_adjoint(pan, u, w)
            if share:
                e, w_e = gate_error_adjoint(u, 0.0)
                spectator_error += share * e
                adjoint = adjoint + share * w_e
            la, lb = back_b(adjoint)
            ga, gb = ga + la, gb + lb
        grad = np.stack([self.steps.T @ ga, self.steps.T @ gb])
        omega = self.samples @ c.T  # (N, 2)
        excess = np.maximum(0.0, np.sum(omega**2, axis=1) / self.max_amplitude**2 - 1)
        penalty = PENALTY * float(np.sum(excess**2))
        grad += (self.samples.T @ (4 * PENALTY * excess[:, None] * omega / self.max_amplitude**2)).T
        total = error + self.leakage_weight * surrogate + spectator_error + penalty
        total += FLOOR
        return {"value": float(np.log(max(total, FLOOR))), "grad": self.max_amplitude * grad.ravel() / total,
                "gate_error": error, "surrogate": surrogate, "max_P2b": float(np.max(p2)),
                "spectator_error": spectator_error, "penalty": penalty}

    def __call__(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        t = self.terms(x)
        return t["value"], t["grad"]


@dataclass(frozen=True)
class OptimalPulse:
    """The best start: the pulse, its numbers as played (true max over the panel's phases), and every start's."""

    pulse: SineSeries
    max_P2b: float
    phase_of_max_rad: float
    gate_error: float
    worst_P2b: float  # over delta +- robust_MHz (:func:`quality`); max_P2b where robust_MHz = 0
    peak_MHz: float
    objective: float
    starts: list
    waveform: pd.DataFrame  # its samples (sampled_waveform columns), from which the numbers are computed


def optimise(panel: Panel, settings: dict, seeds: dict, rate_GSps: float, log=None,
             spectators: tuple = (), spectator_error_weight: float = 0.0) -> OptimalPulse:
    """Multi-start L-BFGS-B of the objective from ``seeds`` ({name: (Shape, amplitude rad/ns)}, projected onto
    the basis) and ``settings['random_starts']`` seeded random perturbations of the first seed.

    ``settings``: the config's ``optimal`` section (basis, max_amplitude_MHz, leakage_weight,
    smooth_max_power, random_starts, max_iterations, seed, robust_MHz, robust_points). Every start's
    numbers are those of its samples at ``rate_GSps`` as played (on ``panel``'s spectator; ``spectators``: further
    panels in the objective, and ``spectator_error_weight`` their qubit errors', :class:`Objective`).
    """
    offsets = tuple(delta_offsets(settings["robust_MHz"], settings["robust_points"]))
    objective = Objective(panel, settings["basis"], settings["max_amplitude_MHz"] / MHZ_PER_RAD_NS,
                          settings["leakage_weight"], settings["smooth_max_power"], rate_GSps, offsets,
                          tuple(spectators), spectator_error_weight)
    starts = {name: objective.project(shape, amplitude) for name, (shape, amplitude) in seeds.items()}
    rng = np.random.default_rng(settings["seed"])
    first = next(iter(starts.values()))
    spread = 0.1 * np.tile(1.0 / np.arange(1, settings["basis"] + 1), 2)  # a smooth random perturbation
    for j in range(settings["random_starts"]):
        starts[f"random {j + 1}"] = first + spread * rng.standard_normal(first.shape)
    runs = []
    for name, x0 in starts.items():
        res = minimize(objective, x0, jac=True, method="L-BFGS-B",
                       options={"maxiter": settings["max_iterations"], "ftol": 1e-15, "gtol": 1e-12})
        pulse = objective.pulse(res.x)
        wave, held = played(pulse, 1.0, rate_GSps)
        q = quality(panel, held, 1.0, rate_GSps, settings["robust_MHz"])
        runs.append({"start": name, "objective": float(res.fun), "iterations": int(res.nit), "pulse": pulse,
                     "waveform": wave, "peak_MHz": peak_MHz(wave), **q})
        if log:
            log(f"start {name}: objective {res.fun:.3f} after {res.nit} iterations; max P2b {q['max_P2b']:.3e} "
                f"(worst {q['worst_P2b']:.3e}), "
                f"gate error {q['gate_error']:.3e}, peak {runs[-1]['peak_MHz']:.1f} MHz")
    best = min(runs, key=lambda r: r["objective"])
    return OptimalPulse(best["pulse"], best["max_P2b"], best["phase_of_max_rad"], best["gate_error"],
                        best["worst_P2b"], best["peak_MHz"], best["objective"],
                        [{k: v for k, v in r.items() if k not in ("pulse", "waveform")} for r in runs], best["waveform"])


def waveform_table(best: OptimalPulse, bias_point: int, tg_ns: float, theta: str) -> pd.DataFrame:
    """The samples of ``best`` in the columns of ``results/waveforms/`` (envelope ``optimal``; parameters: the
    sine coefficients in MHz, JSON)."""
    import json

    wave = best.waveform.copy()
    parameters = json.dumps({"basis": "sin(k pi t / t_g), k = 1..K",
                             "I_MHz": (best.pulse.coefficients[0] * MHZ_PER_RAD_NS).round(9).tolist(),
                             "Q_MHz": (best.pulse.coefficients[1] * MHZ_PER_RAD_NS).round(9).tolist()})
    for key, value in reversed([("bias_point", bias_point), ("tg_ns", float(tg_ns)), ("target", "qa"),
                                ("envelope", "optimal"), ("theta", theta), ("parameters", parameters)]):
        wave.insert(0, key, value)
    return wave
