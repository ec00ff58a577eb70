"""Open-system engine: both transmons, both carriers, cached gate superoperators, sequences.

Sequence frame: every transmon in the frame of its own f01 (its "qubit frame"). Idles
are then free evolution under a time-independent Liouvillian (exact, one expm per
length and member), and a pulse of carrier c started at t0 with drive phase phi acts on
transmon k as P(phi + (w_k - w_c) t0) S_k P^dagger, S_k its cached superoperator (own
frame, phase 0, start 0). The two transmons share no coupling and have independent
local noise, so each evolves on its own (factorised channel, tested against a full
two-transmon mesolve); a quasi-static ensemble member is held fixed through a sequence
and members are averaged with their weights at the end.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import decoherence, model, propagate, pulses, superop
from .cache import cached_arrays, source_digest
from .decoherence import Noise, ensemble, noise_from_table, nodes_needed
from .device import TRANSMONS, TWO_PI, Device
from .gateset import gate_from_row
from .model import driven_transmon
from .pulses import Shape
from .superop import idle_superop, open_transmon, pulse_superop, to_own_frame, vec, unvec, with_phase


@dataclass
class OpenSystem:
    """Device, noise and numerics of an open-system run.

    noise[k]: Noise of transmon k; detunings[k], weights[k]: its quasi-static ensemble
    (rad/ns, sum of weights 1); dt_ns: Magnus step of pulse superoperators.
    """

    device: Device
    levels: int
    dt_ns: float
    noise: dict[str, Noise]
    detunings: dict[str, np.ndarray]
    weights: dict[str, np.ndarray]
    _idle_l0: dict = field(default_factory=dict, repr=False)

    def offset(self, transmon: str, carrier: str) -> float:
        """w_01 of ``transmon`` minus the carrier of ``carrier`` (rad/ns)."""
        return TWO_PI * (self.device.transmons[transmon].f01_GHz - self.device.carrier_GHz(carrier))

    def open_transmon(self, transmon: str, carrier: str):
        return open_transmon(driven_transmon(self.device, transmon, carrier, self.levels),
                             self.noise[transmon], self.detunings[transmon])

    def idle(self, transmon: str, duration_ns: float) -> np.ndarray:
        """Free evolution of every member in the qubit frame (M, D, D), exact.

        exp(L0 t) from the eigendecomposition of L0 (computed once per transmon): with
        separate collapse operators per transition the coherences decay independently
        and the population block is triangular with distinct rates, so L0 is
        diagonalisable; where its eigenvectors are ill-conditioned expm is used instead.
        """
        if transmon not in self._idle_l0:
            l0 = self.open_transmon(transmon, transmon).l0
            w, v = np.linalg.eig(l0)
            ok = bool(np.all(np.linalg.cond(v) < 1e6))
            self._idle_l0[transmon] = (l0, w, v, np.linalg.inv(v) if ok else None)
        l0, w, v, vinv = self._idle_l0[transmon]
        if vinv is None:
            return idle_superop(l0, duration_ns)
        return (v * np.exp(w * duration_ns)[:, None, :]) @ vinv

    def inputs(self, transmon: str, carrier: str) -> dict:
        """Everything a pulse superoperator of ``transmon`` under ``carrier`` depends on."""
        op = driven_transmon(self.device, transmon, carrier, self.levels)
        return {"transmon": transmon, "carrier": carrier, "levels": self.levels, "dt_ns": self.dt_ns,
                "energies_rad_ns": np.real(np.diag(op.h0)).tolist(),
                "lambdas": self.device.lambdas(carrier, transmon, self.levels).tolist(),
                "offset_rad_ns": self.offset(transmon, carrier), "noise": self.noise[transmon].as_dict(),
                "detunings_rad_ns": np.asarray(self.detunings[transmon]).tolist(),
                "code": source_digest(decoherence, model, propagate, pulses, superop)}


def open_system(device: Device, levels: int, dt_ns: float, t_max_us: float, quadrature_tol: float,
                noise: dict[str, Noise] | None = None) -> OpenSystem:
    """The open system of ``device`` with Table S2 noise (or ``noise``) and its ensembles.

    Each transmon gets the fewest Gauss-Hermite nodes whose quasi-static dephasing factor
    is within ``quadrature_tol`` of exp(-sigma^2 t^2 / 2) up to ``t_max_us``.
    """
    noise = noise or {k: noise_from_table(device.transmons[k]) for k in TRANSMONS}
    dets, weights = {}, {}
    for k in TRANSMONS:
        nodes = nodes_needed(noise[k].sigma, 1e3 * t_max_us, quadrature_tol)
        dets[k], weights[k] = ensemble(noise[k].sigma, nodes)
    return OpenSystem(device, levels, dt_ns, noise, dets, weights)


@dataclass(frozen=True)
class GateSuperops:
    """A pulse of one carrier on both transmons: superoperators (M, D, D) in qubit frames.

    Phase 0 and start time 0; keys[k] is the cache key of transmon k's stack.
    """

    carrier: str
    tg_ns: float
    superops: dict[str, np.ndarray]
    offsets: dict[str, float]
    keys: dict[str, str]
    hits: dict[str, bool]


def gate_superops(system: OpenSystem, shape: Shape, amplitude: float, carrier: str,
                  cache_dir=None) -> GateSuperops:
    """Superoperators of a pulse (amplitude rad/ns) of ``carrier`` on both transmons, cached."""
    sops, keys, hits, offsets = {}, {}, {}, {}
    for k in TRANSMONS:
        offsets[k] = system.offset(k, carrier)
        inputs = {**system.inputs(k, carrier), "shape": shape.__dict__, "amplitude_rad_ns": amplitude}

        def compute(k=k):
            s_c = pulse_superop(system.open_transmon(k, carrier), shape, amplitude, system.dt_ns)
            return {"superops": to_own_frame(s_c, offsets[k], shape.tg_ns)}

        arrays, keys[k], hits[k] = cached_arrays(cache_dir, inputs, compute)
        sops[k] = arrays["superops"]
    return GateSuperops(carrier, shape.tg_ns, sops, offsets, keys, hits)


class Register:
    """States of the listed transmons, per ensemble member, through a pulse sequence.

    Time runs from 0 (ns); ``frame[c]`` is the running virtual-Z phase of carrier c.
    """

    def __init__(self, system: OpenSystem, states: dict[str, np.ndarray]):
        self.system, self.t = system, 0.0
        self.frame = {c: 0.0 for c in TRANSMONS}
        self.v = {}
        for k, s in states.items():
            s = np.asarray(s, dtype=complex)
            rho = np.outer(s, s.conj()) if s.ndim == 1 else s
            self.v[k] = np.broadcast_to(vec(rho), (len(system.weights[k]), rho.size)).copy()

    def idle(self, duration_ns: float) -> "Register":
        if duration_ns > 0:
            for k in self.v:
                self.v[k] = np.einsum("mij,mj->mi", self.system.idle(k, duration_ns), self.v[k])
            self.t += duration_ns
        return self

    def pulse(self, gate: GateSuperops, phase_rad: float = 0.0) -> "Register":
        """Apply ``gate`` with drive phase ``phase_rad`` (plus its carrier's frame) starting now."""
        for k in self.v:
            angle = phase_rad + self.frame[gate.carrier] + gate.offsets[k] * self.t
            self.v[k] = np.einsum("mij,mj->mi", with_phase(gate.superops[k], angle), self.v[k])
        self.t += gate.tg_ns
        return self

    def virtual_z(self, carrier: str, angle_rad: float) -> "Register":
        """Rz(angle) on the qubit of ``carrier``: later pulses of that carrier get phase - angle."""
        self.frame[carrier] -= angle_rad
        return self

    def rho(self, transmon: str) -> np.ndarray:
        """Ensemble-averaged density matrix (d, d) of ``transmon`` in its qubit frame."""
        return unvec(self.system.weights[transmon] @ self.v[transmon])


def row_superops(system: OpenSystem, row, cache_dir=None) -> GateSuperops:
    """Superoperators of a row of the gates table (its carrier is its target's f01)."""
    shape, amplitude = gate_from_row(row)
    return gate_superops(system, shape, amplitude, str(row["target"]), cache_dir)


def system_from_settings(device: Device, numerics: dict, settings: dict) -> OpenSystem:
    """The open system of a run: ``settings`` is the config's ``decoherence`` section."""
    return open_system(device, numerics["levels"], settings["superop_dt_ns"], settings["t_max_us"],
                       settings["quadrature_tol"])
