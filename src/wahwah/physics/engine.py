"""Open-system engine: both transmons, both carriers, cached gate superoperators, sequences.

Sequence frame: every transmon in the frame of its own f01 (its "qubit frame"). Idles
are then free evolution under a time-independent Liouvillian (exact, one expm per
length and member), and a pulse of carrier c started at t0 with drive phase phi acts on
transmon k as P(phi + (w_k - w_c) t0) S_k P^dagger, S_k its cached superoperator (own
frame, phase 0, start 0). The two transmons share no coupling and have independent
local noise, so each evolves on its own (factorised channel, tested against a full
two-transmon mesolve); a quasi-static ensemble member is held fixed through a sequence
and members are averaged with their weights at the end. With a correlation time the
members exchange weight at the jump rates: exactly during idles (joint generator of
members and Liouvillians), by a symmetric split (jumps for t_g/2, gate, jumps for t_g/2)
across a pulse.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import expm

from wahwah.physics import awg, decoherence, model, propagate, pulses, superop
from wahwah.cache import cached_arrays, source_digest
from wahwah.physics.decoherence import (Noise, correlated_noise_from_table, ensemble, noise_from_table, nodes_needed,
                          telegraph_ensemble)
from wahwah.physics.device import TRANSMONS, TWO_PI, Device, drive_line
from wahwah.physics.model import driven_transmon
from wahwah.physics.pulses import Shape
from wahwah.physics.superop import (frame_phase_exponents, idle_superop, open_transmon, pulse_superop, to_own_frame,
                                   unvec, vec, with_phase)


def member_apply(stack: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Each member's matrix on its state: stack (M, D, D), v (M, D) or (n, M, D) -> same shape as v."""
    if v.ndim == 2:
        return np.einsum("mij,mj->mi", stack, v)
    return np.matmul(stack, v.transpose(1, 2, 0)).transpose(2, 0, 1)


@dataclass
class OpenSystem:
    """Device, noise and numerics of an open-system run.

    noise[k]: Noise of transmon k; detunings[k], weights[k]: its ensemble (rad/ns, sum of
    weights 1); jumps[k]: None (quasi-static) or the jump generator between members in the
    representation of unweighted member states, K = diag(1/w) W diag(w); dt_ns: Magnus step
    of pulse superoperators.
    """

    device: Device
    levels: int
    dt_ns: float
    noise: dict[str, Noise]
    detunings: dict[str, np.ndarray]
    weights: dict[str, np.ndarray]
    jumps: dict = field(default_factory=dict)
    _idle_l0: dict = field(default_factory=dict, repr=False)  # derived generators and propagators

    def offset(self, transmon: str, carrier: str) -> float:
        """w_01 of ``transmon`` minus the carrier of ``carrier`` (rad/ns)."""
        return TWO_PI * (self.device.transmons[transmon].f01_GHz - self.device.carrier_GHz(carrier))

    def open_transmon(self, transmon: str, carrier: str):
        """The Liouvillian pieces of ``transmon`` under ``carrier`` (built once per system: QuTiP per member is slow)."""
        key = ("open", transmon, carrier)
        if key not in self._idle_l0:
            self._idle_l0[key] = open_transmon(driven_transmon(self.device, transmon, carrier, self.levels),
                                               self.noise[transmon], self.detunings[transmon])
        return self._idle_l0[key]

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

    def jump(self, transmon: str, duration_ns: float) -> np.ndarray | None:
        """exp(K t) (M, M) acting on the member axis, or None without jumps."""
        k = self.jumps.get(transmon)
        if k is None or duration_ns == 0:
            return None
        key = ("jump", transmon, duration_ns)
        if key not in self._idle_l0:
            self._idle_l0[key] = expm(k * duration_ns)
        return self._idle_l0[key]

    def idle_apply(self, transmon: str, duration_ns: float, v: np.ndarray) -> np.ndarray:
        """Member states (..., M, D^2) after an exact idle, with jumps between members if any.

        With jumps the joint generator splits into sectors: the populations (relaxation,
        the same for every member, commuting with the jumps: exp(P t) x exp(K t)) and each
        coherence rho_ij (a rate per member: exp((diag(rates) + K) t), M x M).
        """
        if self.jumps.get(transmon) is None:
            return member_apply(self.idle(transmon, duration_ns), v)
        pop, coh, p_block, rates = self._sectors(transmon)
        key = ("idle", transmon, duration_ns)
        if key not in self._idle_l0:  # propagators per length (sequences reuse a few)
            jumps = self.jumps[transmon]
            gens = rates.T[:, :, None] * np.eye(len(jumps))[None] + jumps[None]  # (n_coh, M, M)
            self._idle_l0[key] = (expm(jumps * duration_ns), expm(p_block * duration_ns).T,
                                  expm(gens * duration_ns))
        left, right, coh_prop = self._idle_l0[key]
        out = np.empty_like(v)
        out[..., pop] = left @ v[..., pop] @ right
        if v.ndim == 2:
            out[:, coh] = np.einsum("cmn,nc->mc", coh_prop, v[:, coh])
        else:  # (n, M, n_coh): one (M, M) @ (M, n) product per coherence
            out[..., coh] = np.matmul(coh_prop, v[..., coh].transpose(2, 1, 0)).transpose(2, 1, 0)
        return out

    def _sectors(self, transmon: str):
        """(population indices, coherence indices, population block, coherence rates (M, n_coh))."""
        key = ("sectors", transmon)
        if key not in self._idle_l0:
            l0 = self.open_transmon(transmon, transmon).l0
            d = self.levels
            pop = [i + d * i for i in range(d)]
            coh = [i for i in range(d * d) if i not in pop]
            p_block = l0[0][np.ix_(pop, pop)]
            c_block = l0[:, coh][:, :, coh]
            rates = np.einsum("mii->mi", c_block)
            separable = (np.allclose(l0[:, pop][:, :, pop], p_block[None])
                         and np.allclose(c_block, rates[:, :, None] * np.eye(len(coh))[None])
                         and np.allclose(l0[:, pop][:, :, coh], 0) and np.allclose(l0[:, coh][:, :, pop], 0))
            if not separable:
                raise NotImplementedError("jumps need a Liouvillian without population-coherence coupling")
            self._idle_l0[key] = (pop, coh, p_block, rates)
        return self._idle_l0[key]

    def idle_channel(self, transmon: str, duration_ns: float) -> np.ndarray:
        """The ensemble-averaged free evolution (D^2, D^2) from a state common to all members."""
        d2 = self.levels**2
        m = len(self.weights[transmon])
        cols = []
        for j in range(d2):
            e = np.zeros(d2, dtype=complex)
            e[j] = 1.0
            cols.append(self.weights[transmon] @ self.idle_apply(transmon, duration_ns, np.tile(e, (m, 1))))
        return np.array(cols).T

    def inputs(self, transmon: str, carrier: str) -> dict:
        """Everything a pulse superoperator of ``transmon`` under ``carrier`` depends on."""
        op = driven_transmon(self.device, transmon, carrier, self.levels)
        return {"transmon": transmon, "carrier": carrier, "levels": self.levels, "dt_ns": self.dt_ns,
                "energies_rad_ns": np.real(np.diag(op.h0)).tolist(),
                "lambdas": self.device.lambdas(carrier, transmon, self.levels).tolist(),
                "offset_rad_ns": self.offset(transmon, carrier), "noise": self.noise[transmon].as_dict(),
                "detunings_rad_ns": np.asarray(self.detunings[transmon]).tolist(),
                "code": source_digest(decoherence, model, propagate, pulses, superop),
                **({} if op.line is None else {"line": dataclasses.asdict(op.line), "line_code": source_digest(awg)})}


def open_system(device: Device, levels: int, dt_ns: float, t_max_us: float, quadrature_tol: float,
                noise: dict[str, Noise] | None = None, correlation_time_us: dict | None = None,
                telegraph_states: int = 25) -> OpenSystem:
    """The open system of ``device`` with Table S2 noise (or ``noise``) and its ensembles.

    Quasi-static transmons (correlation time None) get the fewest Gauss-Hermite nodes whose
    dephasing factor is within ``quadrature_tol`` of exp(-sigma^2 t^2 / 2) up to
    ``t_max_us``; transmons with a correlation time (us) a telegraph ensemble of
    ``telegraph_states`` members and its jump generator.
    """
    tau = {k: (correlation_time_us or {}).get(k) for k in TRANSMONS}
    if noise is None:
        noise = {k: noise_from_table(device.transmons[k]) if tau[k] is None
                 else correlated_noise_from_table(device.transmons[k], tau[k]) for k in TRANSMONS}
    dets, weights, jumps = {}, {}, {}
    for k in TRANSMONS:
        if noise[k].tau_c_ns is None or noise[k].sigma == 0.0:
            nodes = nodes_needed(noise[k].sigma, 1e3 * t_max_us, quadrature_tol)
            dets[k], weights[k] = ensemble(noise[k].sigma, nodes)
            jumps[k] = None
        else:
            dets[k], weights[k], w = telegraph_ensemble(noise[k].sigma, noise[k].tau_c_ns, telegraph_states)
            jumps[k] = w * weights[k][None, :] / weights[k][:, None]
    return OpenSystem(device, levels, dt_ns, noise, dets, weights, jumps)


def noiseless(system: OpenSystem) -> OpenSystem:
    """The same device and numerics without decoherence (one member, no dissipation): coherent errors only."""
    zero = Noise(np.inf, np.inf, 0.0, 0.0)
    return open_system(system.device, system.levels, system.dt_ns, 1.0, 1.0, noise={k: zero for k in TRANSMONS})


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


def ideal_gate_superops(system: OpenSystem, carrier: str, unitary: np.ndarray, tg_ns: float) -> GateSuperops:
    """An ideal gate of ``carrier``: ``unitary`` (2 x 2 on levels 0, 1, or d x d) halfway through t_g of free decay.

    The carrier's transmon gets exp(L0 t_g/2) Ad(U) exp(L0 t_g/2) per member in the carrier's frame
    (where U is meant: for a 1-2 carrier, levels 1 and 2 are degenerate there), taken to its own frame;
    the other transmon free evolution exp(L0 t_g): the decoherence limit of a gate (no leakage, no crosstalk).
    """
    d = system.levels
    u = np.eye(d, dtype=complex)
    u[: len(unitary), : len(unitary)] = unitary
    ad = np.kron(u.conj(), u)  # vec(U rho U^dagger) = (U* kron U) vec(rho), column stacking
    target = drive_line(carrier)
    sops, offsets = {}, {}
    for k in TRANSMONS:
        offsets[k] = system.offset(k, carrier)
        if k == target:
            half = expm(system.open_transmon(k, carrier).l0 * (tg_ns / 2))
            sops[k] = to_own_frame(half @ ad @ half, offsets[k], tg_ns)
        else:
            sops[k] = system.idle(k, tg_ns)
    return GateSuperops(carrier, tg_ns, sops, offsets, {k: "" for k in TRANSMONS}, {k: False for k in TRANSMONS})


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
                self.v[k] = self.system.idle_apply(k, duration_ns, self.v[k])
            self.t += duration_ns
        return self

    def pulse(self, gate: GateSuperops, phase_rad: float = 0.0) -> "Register":
        """Apply ``gate`` with drive phase ``phase_rad`` (plus its carrier's frame) starting now."""
        for k in self.v:
            angle = phase_rad + self.frame[gate.carrier] + gate.offsets[k] * self.t
            half = self.system.jump(k, gate.tg_ns / 2)
            v = self.v[k] if half is None else half @ self.v[k]
            v = np.einsum("mij,mj->mi", with_phase(gate.superops[k], angle), v)
            self.v[k] = v if half is None else half @ v
        self.t += gate.tg_ns
        return self

    def virtual_z(self, carrier: str, angle_rad: float) -> "Register":
        """Rz(angle) on the qubit of ``carrier``: later pulses of that carrier get phase - angle."""
        self.frame[carrier] -= angle_rad
        return self

    def rho(self, transmon: str) -> np.ndarray:
        """Ensemble-averaged density matrix (d, d) of ``transmon`` in its qubit frame."""
        return unvec(self.system.weights[transmon] @ self.v[transmon])


class Batch:
    """One transmon through n sequences of equal timing at once: states (n, M, D^2) in its qubit frame.

    The sequences share the time grid (ns from 0) but not their gates: each pulse takes a
    drive phase per sequence (frames and virtual Zs are the caller's), and sequences whose
    gate is the identity idle for the pulse's duration instead (exactly).
    """

    def __init__(self, system: OpenSystem, transmon: str, state: np.ndarray, n: int):
        s = np.asarray(state, dtype=complex)
        rho = np.outer(s, s.conj()) if s.ndim == 1 else s
        self.system, self.transmon, self.t = system, transmon, 0.0
        self.v = np.broadcast_to(vec(rho), (n, len(system.weights[transmon]), rho.size)).copy()
        self._phase_diff = frame_phase_exponents(system.levels)

    def copy(self) -> "Batch":
        out = object.__new__(Batch)
        out.__dict__.update(self.__dict__)
        out.v = self.v.copy()
        return out

    def idle(self, duration_ns: float) -> "Batch":
        if duration_ns > 0:
            self.v = self.system.idle_apply(self.transmon, duration_ns, self.v)
            self.t += duration_ns
        return self

    def pulse(self, gate: GateSuperops, phase_rad: np.ndarray, active: np.ndarray | None = None) -> "Batch":
        """``gate`` with drive phase ``phase_rad`` (n,) starting now; ``active`` False: idle instead."""
        k = self.transmon
        if active is not None and not active.any():
            return self.idle(gate.tg_ns)
        still = None if active is None or active.all() else ~np.asarray(active)
        idled = None if still is None else self.system.idle_apply(k, gate.tg_ns, self.v[still])  # those rows only
        angle = np.asarray(phase_rad, dtype=float) + gate.offsets[k] * self.t
        p = np.exp(1j * np.multiply.outer(angle, self._phase_diff))[:, None, :]  # (n, 1, D^2)
        half = self.system.jump(k, gate.tg_ns / 2)
        v = self.v if half is None else half @ self.v
        v = p * member_apply(gate.superops[k], p.conj() * v)
        v = v if half is None else half @ v
        if still is not None:
            v[still] = idled
        self.v = v
        self.t += gate.tg_ns
        return self

    def pulse_select(self, gates: list[GateSuperops], which: np.ndarray, phase_rad: np.ndarray) -> "Batch":
        """One slot in which sequence s plays ``gates[which[s]]`` (all of one duration), or idles (which = -1)."""
        start, t0 = self.v, self.t
        out = self.system.idle_apply(self.transmon, gates[0].tg_ns, start)
        for i, gate in enumerate(gates):
            if np.any(which == i):
                self.v, self.t = start, t0
                self.pulse(gate, phase_rad)
                out = np.where((which == i)[:, None, None], self.v, out)
        self.v, self.t = out, t0 + gates[0].tg_ns
        return self

    def populations(self) -> np.ndarray:
        """Ensemble-averaged level populations (n, d)."""
        d = self.system.levels
        return np.real(np.einsum("m,nmi->ni", self.system.weights[self.transmon], self.v[:, :, :: d + 1]))

    def pulse_populations(self, gate: GateSuperops, phase_rad: np.ndarray) -> np.ndarray:
        """The populations (n, d) that ``pulse(gate, phase_rad)`` then ``populations()`` would give; the state is kept.

        Exact reassociation: the drive phase leaves populations unchanged (only the phase
        conjugation of the input remains), only the d population rows of the superoperator are
        applied, and the jumps after the pulse fold into the weights.
        """
        k, d = self.transmon, self.system.levels
        angle = np.asarray(phase_rad, dtype=float) + gate.offsets[k] * self.t
        p_conj = np.exp(-1j * np.multiply.outer(angle, self._phase_diff))[:, None, :]  # (n, 1, D^2)
        half = self.system.jump(k, gate.tg_ns / 2)
        w = self.system.weights[k] if half is None else self.system.weights[k] @ half
        v = self.v if half is None else half @ self.v
        rows = w[:, None, None] * gate.superops[k][:, :: d + 1, :]  # (M, d, D^2)
        n, m, dd = v.shape
        return np.real((p_conj * v).reshape(n, m * dd) @ rows.transpose(0, 2, 1).reshape(m * dd, d))


def system_from_settings(device: Device, numerics: dict, settings: dict) -> OpenSystem:
    """The open system of a run: ``settings`` is the config's ``decoherence`` section."""
    return open_system(device, numerics["levels"], settings["superop_dt_ns"], settings["t_max_us"],
                       settings["quadrature_tol"], correlation_time_us=settings["correlation_time_us"],
                       telegraph_states=settings["telegraph_states"])
