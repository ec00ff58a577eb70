"""Simultaneous gates and simultaneous RB of a pair of transmons (issue 15; docs/modelling/chip.md).

Gates: both carriers' pi (or pi/2) pulses played at once, each transmon under both fields
(:mod:`wahwah.physics.multitone`), in its own qubit frame; the error up to a virtual Z and the
leakage of each transmon's gate against the same pulse alone, over the relative phase psi of the
two carriers (uniform grid), which in a sequence changes from slot to slot by (w_a - w_b) t0.
Families (:data:`FAMILIES`): DRAG on both, the RB stage's Wah-Wah on the first with DRAG on the second,
and jointly optimised sine series on both (:mod:`wahwah.control.joint`, started from the DRAG pair).

RB: standard (one carrier) and alternating (the other carrier centred in each buffer) as
:mod:`wahwah.experiments.rb` runs them, and simultaneous: slot k plays both carriers' Pauli pulses
at once, a buffer t_b, both pi/2 pulses at once, a buffer (t_s = 2 (t_g + t_b)). Where both
sequences pulse, the pair's superoperator at the slot's relative phase (its interpolant,
:class:`wahwah.physics.multitone.PairSuperops`); where one pulses, its single-carrier gate; where
neither, an idle. Virtual Zs as in RB: each pulse's own and the one it induces on the other transmon
(here the coherent phase of the pulse alone on the spectator, in the spectator's frame), added per
active pulse; where both pulse, the pair's own virtual Z on each transmon (circular mean over psi).
"""

from __future__ import annotations

from dataclasses import dataclass

import json

import numpy as np
import pandas as pd

from wahwah.control.gates import gate_errors, internal_leakages, virtual_z
from wahwah.control.joint import optimise_joint
from wahwah.control.optimal import SineSeries
from wahwah.control.gateset import calibrate_spec, gate_from_row, gate_row, gate_specs
from wahwah.experiments.rb import PulsePair, RBResult, Run, data_points, simulate_rb, slot_codes, sweep
from wahwah.experiments.rb_sequences import PULSE, VIRTUAL_Z, Sequences, n_max_for
from wahwah.physics.device import Device
from wahwah.physics.engine import OpenSystem, gate_superops
from wahwah.physics.multitone import PairSuperops, Tone, pair_pulse, pair_superops, transmon_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS

# family -> (envelope, parameters) of each transmon of the pair (first, second): RB's choices
FAMILIES = {"drag": (("drag", "calibrated"), ("drag", "calibrated")),
            "wahwah": (("wahwah", "paper"), ("drag", "calibrated")),
            "joint": (("joint", "optimised"), ("joint", "optimised"))}
PAIR = "pair"  # compensation key of a slot where both pulse: (transmon, PAIR, theta) -> its virtual Z


def pair_pulse_table(device: Device, pair: tuple[str, str], cfg: dict, tg_ns: float, levels: int,
                     dt_ns: float) -> pd.DataFrame:
    """The DRAG and Wah-Wah pulses on the pair at ``tg_ns``, calibrated on ``device`` (gates-table columns),
    with their own virtual Z and the phase each induces on the other transmon alone (rad).

    DRAG: A_theta and beta calibrated; Wah-Wah (first transmon only): Table S3's A_m, f_m, beta, A_theta
    calibrated. ``cfg`` holds pulses, numerics and calibration of the run.
    """
    specs = [s for s in gate_specs({**cfg, "gate_times_ns": [tg_ns]}, device.bias_point)
             if s.target in pair and any((s.envelope, s.parameters) == f[pair.index(s.target)]
                                         for f in FAMILIES.values())]
    rows = []
    for spec in specs:
        gate = calibrate_spec(device, spec, cfg["pulses"], cfg["numerics"], cfg["calibration"]["xtol"])
        row = gate_row(spec, gate)
        rows.append({**row, "carrier": spec.target,
                     **induced_phases(device, pair, spec.target, spec.theta, gate_from_row(row), levels, dt_ns)})
    return pd.DataFrame(rows)


def induced_phases(device: Device, pair: tuple[str, str], target: str, theta: str, pulse: tuple, levels: int,
                   dt_ns: float) -> dict:
    """own_phase_rad (the pulse's virtual Z), spectator, spectator_phase_rad (its Rz on the other transmon) of a
    pulse (shape, amplitude) of ``target`` played alone, from the propagators in the transmons' own frames."""
    spectator = pair[1 - pair.index(target)]
    own = transmon_propagator(device, target, [Tone(target, *pulse)], levels, dt_ns)
    spec = transmon_propagator(device, spectator, [Tone(target, *pulse)], levels, dt_ns)
    return {"own_phase_rad": virtual_z(own, THETAS[theta]), "spectator": spectator,
            "spectator_phase_rad": virtual_z(spec, 0.0)}


def joint_pulse_rows(device: Device, pair: tuple[str, str], start: dict, tg_ns: float, settings: dict, levels: int,
                     dt_ns: float) -> list[dict]:
    """Jointly optimised pi and pi/2 pairs (:func:`wahwah.control.joint.optimise_joint`) from ``start`` (transmon ->
    theta -> (shape, amplitude)); rows of the pulses table, the sine coefficients (MHz) as JSON ``parameters``."""
    rows = []
    for theta in THETAS:
        best = optimise_joint(device, pair, THETAS[theta], tg_ns, {k: start[k][theta] for k in pair}, settings,
                              levels, dt_ns)
        for k in pair:
            coef = best.pulses[k].coefficients * MHZ_PER_RAD_NS
            rows.append({"tg_ns": tg_ns, "target": k, "carrier": k, "envelope": "joint", "theta": theta,
                         "parameters": "optimised",
                         "coefficients": json.dumps({"I_MHz": coef[0].round(9).tolist(),
                                                     "Q_MHz": coef[1].round(9).tolist()}),
                         **induced_phases(device, pair, k, theta, (best.pulses[k], 1.0), levels, dt_ns),
                         "objective_mean_error": best.mean_error[k], "objective_worst_error": best.worst_error[k],
                         "start_mean_error": best.start_mean_error[k], "objective_alone_error": best.alone_error[k],
                         "iterations": best.iterations})
    return rows


def pulse_of(row) -> tuple:
    """(shape, amplitude rad/ns) of a pulses-table row: a gates-table row, or a joint sine series (amplitude 1)."""
    if row["envelope"] != "joint":
        return gate_from_row(row)
    coef = json.loads(row["coefficients"])
    return SineSeries(float(row["tg_ns"]), np.array([coef["I_MHz"], coef["Q_MHz"]]) / MHZ_PER_RAD_NS), 1.0


def family_pulses(table: pd.DataFrame, pair: tuple[str, str], family: str) -> dict[str, dict[str, tuple]]:
    """transmon -> theta -> (shape, amplitude rad/ns) of a family, or {} where the table lacks it."""
    out = {}
    for k, (env, params) in zip(pair, FAMILIES[family]):
        rows = table[(table.target == k) & (table.envelope == env) & (table.parameters == params)]
        if len(rows) != len(THETAS):
            return {}
        out[k] = {r.theta: pulse_of(r) for _, r in rows.iterrows()}
    return out


def simultaneous_gate_rows(device: Device, pair: tuple[str, str], pulses: dict, family: str, levels: int,
                           dt_ns: float, phases: int) -> list[dict]:
    """Per theta and transmon: error (up to a virtual Z) and leakage of its gate alone and with the other
    carrier's pulse at once, mean and worst over ``phases`` relative phases psi in [0, 2 pi)."""
    psi = 2 * np.pi * np.arange(phases) / phases
    rows = []
    for theta in THETAS:
        for i, k in enumerate(pair):
            other = pair[1 - i]
            own = Tone(k, *pulses[k][theta])
            alone = transmon_propagator(device, k, [own], levels, dt_ns)
            both = np.array([transmon_propagator(device, k, [own, Tone(other, *pulses[other][theta], float(p))],
                                                 levels, dt_ns) for p in psi])
            err, leak = gate_errors(both, THETAS[theta]), internal_leakages(both)
            vz = np.array([virtual_z(u, THETAS[theta]) for u in both])
            rows.append({"family": family, "theta": theta, "transmon": k, "other": other,
                         "gate_error_alone": float(gate_errors(alone, THETAS[theta])),
                         "leakage_alone": float(internal_leakages(alone)),
                         "gate_error_simultaneous_mean": err.mean(), "gate_error_simultaneous_max": err.max(),
                         "leakage_simultaneous_mean": leak.mean(), "leakage_simultaneous_max": leak.max(),
                         "virtual_z_alone_rad": virtual_z(alone, THETAS[theta]),
                         "virtual_z_simultaneous_rad": float(np.angle(np.mean(np.exp(1j * vz)))),
                         "virtual_z_simultaneous_spread_rad": float(np.ptp(np.unwrap(vz))),
                         "relative_phases": phases})
    return rows


@dataclass(frozen=True)
class FamilyGates:
    """Superoperators of a family's pulses: per carrier its PulsePair, per theta the PairSuperops of both at once."""

    pulses: dict[str, PulsePair]
    pairs: dict[str, PairSuperops]


def family_gates(system: OpenSystem, pair: tuple[str, str], pulses: dict, phase_points: int,
                 cache_dir=None) -> FamilyGates:
    """:class:`FamilyGates` of ``pulses`` (transmon -> theta -> (shape, amplitude)) on ``system``."""
    singles = {c: PulsePair(*(gate_superops(system, *pulses[c][th], c, cache_dir) for th in ("pi", "pi/2")))
               for c in pair}
    pairs = {th: pair_superops(system, Tone(pair[0], *pulses[pair[0]][th]), Tone(pair[1], *pulses[pair[1]][th]),
                               pair, phase_points) for th in THETAS}
    return FamilyGates(singles, pairs)


class SimultaneousRun(Run):
    """RB slots in which both carriers play at once."""

    def __init__(self, system, sequences, gates: FamilyGates, compensation, n):
        super().__init__(system, sequences, gates.pulses, compensation, n)
        self.pairs = gates.pairs

    def both(self, theta: str, codes: dict[str, np.ndarray], phases: dict[str, np.ndarray]) -> None:
        """One slot of both carriers: the pair where both pulse, a single gate where one does, idles elsewhere."""
        first, second = self.pairs[theta].carriers
        act = {c: codes[c] == PULSE for c in (first, second)}
        drive = {c: phases[c] + self.frame[c] for c in (first, second)}
        cases = [(act[first] & act[second], None), (act[first] & ~act[second], first),
                 (~act[first] & act[second], second)]
        tg = self.pairs[theta].tg_ns
        for b in self.batch.values():
            start, t0 = b.v, b.t
            out = b.system.idle_apply(b.transmon, tg, start)
            for mask, alone in cases:
                if not mask.any():
                    continue
                b.v, b.t = start, t0
                if alone is None:
                    pair_pulse(b, self.pairs[theta], drive[first], drive[second])
                else:
                    b.pulse(self.pulses[alone].gate(theta), drive[alone])
                out = np.where(mask[:, None, None], b.v, out)
            b.v, b.t = out, t0 + tg
        both = act[first] & act[second]
        for c in (first, second):
            self.frame[c] = self.frame[c] - np.where(codes[c] == VIRTUAL_Z, phases[c], 0.0)
        for k in self.frame:  # alone: each pulse's own and induced phases; both: the pair's (else their sum)
            single = {c: self.comp.get((k, c, theta), 0.0) for c in (first, second)}
            paired = self.comp.get((k, PAIR, theta), single[first] + single[second])
            step = sum(np.where(act[c] & ~both, single[c], 0.0) for c in (first, second))
            self.frame[k] = self.frame[k] + step + np.where(both, paired, 0.0)


def simulate_simultaneous(system: OpenSystem, sequences: dict[str, Sequences], gates: FamilyGates, tb_ns: float,
                          n_points: np.ndarray, compensation: dict | None = None) -> RBResult:
    """Simultaneous RB of both carriers of ``gates.pairs`` (sequences of equal count and n_max)."""
    n = next(iter(sequences.values())).n_sequences
    n_max = min(s.n_max for s in sequences.values())
    run = SimultaneousRun(system, sequences, gates, compensation or {}, n)

    def slot(r: SimultaneousRun, role: str, k: int) -> None:
        codes = {c: slot_codes(s, role) for c, s in sequences.items()}
        r.both("pi" if role == "pauli" else "pi/2", {c: v[0][:, k] for c, v in codes.items()},
               {c: v[1][:, k] for c, v in codes.items()})
        r.idle(tb_ns)

    return sweep(run, slot, n_points, n_max, sequences)


def compensation_of(table: pd.DataFrame, pair: tuple[str, str], family: str, spectators: bool = True,
                    gates: pd.DataFrame | None = None) -> dict:
    """(transmon, carrier, theta) -> alpha (rad) of a family's pulses: each pulse's own and its spectator's; with
    ``spectators`` and the simultaneous-gates table ``gates``, (transmon, PAIR, theta): the virtual Z of the pair
    played at once (circular mean over the relative phase, ``virtual_z_simultaneous_rad``)."""
    out = {}
    if spectators and gates is not None:
        for _, r in gates[gates.family == family].iterrows():
            out[(r.transmon, PAIR, r.theta)] = float(r.virtual_z_simultaneous_rad)
    for k, (env, params) in zip(pair, FAMILIES[family]):
        for _, r in table[(table.target == k) & (table.envelope == env) & (table.parameters == params)].iterrows():
            out[(k, k, r.theta)] = float(r.own_phase_rad)
            if spectators:
                out[(r.spectator, k, r.theta)] = float(r.spectator_phase_rad)
    return out


def protocols(system: OpenSystem, sequences: dict[str, Sequences], gates: FamilyGates, pair: tuple[str, str],
              tg_ns: float, tb_ns: dict[str, float], span_ns: float, n_points: int,
              compensation: dict) -> dict[tuple[str, str], tuple[float, np.ndarray, np.ndarray]]:
    """(protocol, transmon) -> (t_s, data points N, fidelities (S, n_p)) of standard (each alone), alternating
    (``pair[0]`` first) and simultaneous RB at the buffers ``tb_ns[protocol]``."""
    out = {}
    for protocol, tb in tb_ns.items():
        n_max = n_max_for(span_ns, tg_ns, tb)
        seqs = {c: sequences[c].truncated(n_max) for c in pair}
        points = data_points(n_max, n_points)
        ts = 2 * (tg_ns + tb)
        if protocol == "standard":
            for c in pair:
                res = simulate_rb(system, {c: seqs[c]}, {c: gates.pulses[c]}, tb, points, compensation, (c,))
                out[(protocol, c)] = (ts, res.n_pi2, res.fidelity(c))
            continue
        if protocol == "alternating":
            res = simulate_rb(system, seqs, gates.pulses, tb, points, compensation, pair)
        else:
            res = simulate_simultaneous(system, seqs, gates, tb, points, compensation)
        for c in pair:
            out[(protocol, c)] = (ts, res.n_pi2, res.fidelity(c))
    return out
