"""Posterior-predictive members (issue 21): the fast paths against the direct simulation."""

import numpy as np
import pandas as pd

from wahwah.experiments.predictive import PULSES, Reduced, rb_decays, rb_from_twin
from wahwah.experiments.rb import ideal_pairs
from wahwah.experiments.rb_sequences import draw_sequences, n_max_for
from wahwah.physics.engine import open_system
from wahwah.physics.pulses import THETAS

from conftest import DT_NS, OPEN_LEVELS

TG, SPAN = 16.0, 400.0


def test_reduced_rb_cut_from_its_full_twin_is_the_simulated_one(device):
    """A reduced member's RB taken from the per-sequence arrays of its full-count twin (same device) equals
    simulating its subset of sequences and buffers directly; a buffer the twin lacks falls back (None)."""
    system = open_system(device, OPEN_LEVELS, DT_NS, 1.0, 1e-3)
    ideal = ideal_pairs(system, TG)
    pairs = {p: ideal[p[0]] for p in PULSES}
    table = pd.DataFrame([{"carrier": c, "envelope": e, "parameters": p, "theta": th, "spectator": "qb" if c == "qa" else "qa",
                           "own_phase_rad": 0.1 * k, "spectator_phase_rad": 0.05 * k + 0.02}
                          for k, ((c, e, p), th) in enumerate((x, th) for x in PULSES for th in THETAS)])
    n_max = n_max_for(SPAN, TG, 2.0)
    seqs = {k: draw_sequences(k, "experiment", n_max, 2, 3, seed) for seed, k in enumerate(("qa", "qb"), 7)}
    qpt = draw_sequences("qa", "experiment", 5, 1, 2, 1)
    full = Reduced(TG, (2.0, 6.0, 10.0), 20.0, SPAN, 6, seqs, qpt, 2.0, (100.0,))
    index = tuple(int(i) for i in seqs["qa"].subset_index(3))
    reduced = Reduced(TG, (2.0, 10.0), 20.0, SPAN, 6, {k: s.subset(3) for k, s in seqs.items()}, qpt, 2.0, (100.0,), index)
    _, arrays = rb_decays(system, pairs, table, full)
    cut, _ = rb_from_twin(reduced, full, arrays)
    direct, _ = rb_decays(system, pairs, table, reduced)
    assert len(cut) == len(direct) and set(cut.case) == {"qb_standard", "qa_standard", "alt_drag", "alt_wahwah"}
    pd.testing.assert_frame_equal(cut.reset_index(drop=True), direct.reset_index(drop=True), rtol=1e-12, atol=1e-14)
    assert (direct.fidelity_mean < 1 - 1e-4).any() and (direct.n_sequences == 3).all()  # decays, on the subset
    other = Reduced(TG, (2.0, 14.0), 20.0, SPAN, 6, reduced.rb_sequences, qpt, 2.0, (100.0,), index)
    assert rb_from_twin(other, full, arrays) is None
