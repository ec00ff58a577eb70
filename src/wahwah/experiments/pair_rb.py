"""Randomized benchmarking on the coupled pair (bus exchange J): the held-out RB of the predictive stage,
simulated by the pair engine (:mod:`wahwah.physics.pair_engine`) instead of the product engine.

The same gate set (:func:`wahwah.experiments.predictive.gate_set`: the product model's calibrated A_theta,
beta and virtual Zs, the calibrated transmon's partner in |0>), the same sequences, slots and data points
(:func:`wahwah.experiments.rb.interleave`), the same cases (:data:`predictive.RB_CASES`); only the
propagation differs: one d^2-level density matrix per sequence, every pulse of either carrier acting on
the pair with J. At J = 0 it equals the product engine at the same (Markovian) noise.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row
from wahwah.experiments.predictive import Reduced, gate_set, member_system, rb_decays
from wahwah.experiments.rb import PulsePair, RBResult, Run, interleave
from wahwah.experiments.rb_sequences import PULSE, Sequences
from wahwah.physics.device import TRANSMONS
from wahwah.physics.pair_engine import PairBatch, PairSystem, pair_system


class _Marginal:
    """One transmon's view of a :class:`PairBatch` (what :func:`wahwah.experiments.rb.sweep` reads)."""

    def __init__(self, state: PairBatch, transmon: str):
        self.state, self.transmon = state, transmon

    def populations(self) -> np.ndarray:
        return self.state.populations()[self.transmon]


class PairRun(Run):
    """:class:`wahwah.experiments.rb.Run` on the pair: one state, pulses of either carrier act on it whole."""

    def __init__(self, system: PairSystem, sequences: dict[str, Sequences], pulses: dict[str, PulsePair],
                 compensation: dict, n: int, transmons: tuple[str, ...] = TRANSMONS):
        self.system, self.seqs, self.pulses, self.comp = system, sequences, pulses, compensation
        self.state, self.transmons = PairBatch(system, n), tuple(transmons)
        self.frame = {c: np.zeros(n) for c in sequences}

    @property
    def batch(self) -> dict[str, _Marginal]:
        return {k: _Marginal(self.state, k) for k in self.transmons}

    def copy(self) -> "PairRun":
        out = object.__new__(type(self))
        out.__dict__.update(self.__dict__)
        out.state = self.state.copy()
        out.frame = {c: f.copy() for c, f in self.frame.items()}
        return out

    def gate(self, carrier: str, theta: str, code: np.ndarray, phase: np.ndarray) -> None:
        self.state.pulse(self.pulses[carrier].gate(theta), phase + self.frame[carrier], code == PULSE)
        self.advance(carrier, theta, code, phase)

    def idle(self, duration_ns: float) -> None:
        self.state.idle(duration_ns)


def simulate_pair_rb(system: PairSystem, sequences: dict[str, Sequences], pulses: dict[str, PulsePair],
                     tb_ns: float, n_points: np.ndarray, compensation: dict | None = None,
                     order: tuple[str, ...] | None = None, transmons: tuple[str, ...] = TRANSMONS) -> RBResult:
    """:func:`wahwah.experiments.rb.simulate_rb` on the pair (``pulses[c]``: PulsePair of :class:`PairGate`)."""
    order = tuple(order or sequences)
    run = PairRun(system, sequences, pulses, compensation or {}, next(iter(sequences.values())).n_sequences,
                  transmons)
    return interleave(run, sequences, order, pulses[order[0]].pi.tg_ns, tb_ns, n_points)


def pair_pulse_pairs(system: PairSystem, table: pd.DataFrame) -> dict:
    """(carrier, envelope, parameters) -> PulsePair of pair gates of the gate-set ``table``'s rows."""
    out = {}
    for (carrier, env, params), rows in table.groupby(["carrier", "envelope", "parameters"]):
        gates = {r.theta: system.gate(*gate_from_row(r), carrier) for _, r in rows.iterrows()}
        out[(carrier, env, params)] = PulsePair(gates["pi"], gates["pi/2"])
    return out


def pair_rb_decays(system: PairSystem, table: pd.DataFrame, reduced: Reduced) -> pd.DataFrame:
    """Mean decays (rows of :func:`predictive.rb_decays`) of the predictive stage's RB cases on the pair."""
    return rb_decays(system, pair_pulse_pairs(system, table), table, reduced, simulate=simulate_pair_rb)[0]


def member_pair_decays(raw: dict, theta: dict[str, float], cfg: dict, settings: dict, reduced: Reduced,
                       memo: dict | None = None) -> tuple[pd.DataFrame, float]:
    """(mean decays on the pair, J/2pi in MHz) of the device mapping ``raw`` with ``theta`` written in (as
    :func:`predictive.member_system`); the gate set is the product model's (:func:`predictive.gate_set`, ``memo``
    shared between calls), the noise its Markovian part (:func:`wahwah.physics.pair_engine.pair_system`)."""
    device, system = member_system(raw, theta, cfg, settings)
    table = gate_set(device, cfg, reduced.tg_ns, memo)
    return pair_rb_decays(pair_system(system), table, reduced), device.extensions.bus_coupling_MHz
