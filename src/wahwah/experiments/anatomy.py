"""Alternating RB of a crossed design of sequences (issue 19, §3): which transmon's sequence the spread follows.

The RB stage pairs Q_a's sequence s with Q_b's sequence s. Here every one of ``qa_count`` Q_a
sequences is played with every one of ``qb_count`` Q_b sequences (both taken evenly over the drawn
list, so over the trains), so that a two-way analysis of variance (``analysis.anatomy``) can tell
the share of the spread carried by the particular sequence of Q_a rotations from that of Q_b's own.
"""

from __future__ import annotations

import numpy as np

from wahwah.experiments.rb import Case, data_points, simulate_rb
from wahwah.experiments.rb_sequences import Sequences, n_max_for


def take(seqs: Sequences, index: np.ndarray) -> Sequences:
    """The sequences at ``index`` (repeats allowed), in that order."""
    return Sequences(**{**seqs.__dict__, **{k: v[index] for k, v in seqs.__dict__.items()
                                            if isinstance(v, np.ndarray)}})


def crossed_rb(system, case: Case, target: str, pulses: dict, sequences: dict[str, Sequences], compensation: dict,
               tg_ns: float, tb_ns: float, span_ns: float, n_points: int, qa_count: int,
               qb_count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(data points N (m,), fidelity and leaked population of ``target`` (qa_count, qb_count, m)) of the
    alternating ``case`` with every pairing of Q_a's and Q_b's sequences (only the target simulated).

    ``pulses[(carrier, envelope, parameters)]``: PulsePair; ``sequences[c]``: the drawn sequences of c.
    """
    n_max = n_max_for(span_ns, tg_ns, tb_ns)
    counts = {"qa": qa_count, "qb": qb_count}
    picks = {c: sequences[c].subset_index(counts[c]) for c in case.carriers}
    i, j = np.meshgrid(np.arange(len(picks["qa"])), np.arange(len(picks["qb"])), indexing="ij")
    rows = {"qa": picks["qa"][i.ravel()], "qb": picks["qb"][j.ravel()]}
    seqs = {c: take(sequences[c].truncated(n_max), rows[c]) for c in case.carriers}
    result = simulate_rb(system, seqs, {d[0]: pulses[d] for d in case.drives}, tb_ns, data_points(n_max, n_points),
                         compensation, order=case.carriers, transmons=(target,))
    shape = i.shape + (len(result.n_pi2),)
    return result.n_pi2, result.fidelity(target).reshape(shape), result.leaked(target).reshape(shape)
