"""The paper's QPT protocol run again and again with fresh seeds (issue 19, §4): the virtual experiment.

One repeat is the supplement's "Quantum process tomography" as ``experiments.qpt`` simulates it:
six preparations U_n of Q_b, an idle t_i during which Q_a plays RB pulse trains back to back
(``trains`` x ``randomisations`` = 64 sequences, "8 seeds, 8 Pauli randomizations per seed"),
fifteen pre-rotations V_m, dispersive readout. Every repeat draws new Q_a sequences from its own
seed (the same draw for every Q_a scenario of the repeat: DRAG and Wah-Wah are played on the same
sequences, as one experiment would), and new shot noise (``analysis.qpt_distribution``). True
idling does not depend on the sequences: it is simulated once and only its readout is repeated.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from wahwah.experiments.qpt import QaTrain, simulate_qpt
from wahwah.experiments.protocol import repeated_sequences
from wahwah.experiments.rb_sequences import Sequences, n_max_for

# every (scenario, parameters) the stage knows, in a fixed order: its index keys the shot-noise seed
SCENARIOS = (("true_idle", "none"), ("drag_rb", "calibrated"), ("drag_rb", "paper"), ("wahwah_rb", "paper"),
             ("wahwah_rb", "optimised"))


def shot_rng(seed: int, repeat: int, scenario: tuple[str, str]) -> np.random.Generator:
    """The readout's generator of one repeat and scenario (a ``SCENARIOS`` entry), independent of the sequences'
    seeds (``experiments.protocol.repeat_seed``: keys [seed, repeat, 0, 0])."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(repeat), 2, SCENARIOS.index(tuple(scenario))]))


def repeat_sequences(qpt: dict, tg_ns: float, t_idle_max_ns: float, seed: int, repeats: int) -> Sequences:
    """Q_a's sequences of ``repeats`` repeats, stacked (repeat-major): each repeat's trains x randomisations
    as ``qa_sequences`` shapes them (long enough for the longest idle), drawn from the repeat's own seed."""
    n_max = n_max_for(t_idle_max_ns + tg_ns + qpt["tb_ns"], tg_ns, qpt["tb_ns"]) + 1  # as qa_sequences
    return repeated_sequences("qa", "experiment", n_max, qpt["trains"], qpt["randomisations"], seed, repeats)


def rows_of(seqs: Sequences, lo: int, hi: int) -> Sequences:
    """Sequences ``lo`` ... ``hi`` - 1 of ``seqs``."""
    return Sequences(**{**seqs.__dict__, **{k: v[lo:hi] for k, v in seqs.__dict__.items() if isinstance(v, np.ndarray)}})


def simulate_repeats(system, pulses, t_idle_ns: np.ndarray, train: QaTrain | None, sequences: Sequences,
                     repeats: int, batch: int = 2, log=None) -> list[dict]:
    """``simulate_qpt`` of every repeat: one dict (populations, channel_out, t_idle_ns) per repeat.

    ``sequences``: ``repeat_sequences``' stack; ``train``: Q_a's pulses of the scenario (its sequences
    replaced by each repeat's), None for true idling (simulated once, the same dict for every repeat);
    ``batch`` repeats are simulated at once (memory grows with it).
    """
    if train is None:
        return [simulate_qpt(system, pulses, t_idle_ns, None)] * repeats
    n = sequences.n_sequences // repeats
    results = []
    for start in range(0, repeats, batch):
        stop = min(start + batch, repeats)
        sim = simulate_qpt(system, pulses, t_idle_ns, replace(train, sequences=rows_of(sequences, start * n, stop * n)))
        for i in range(stop - start):
            results.append({"t_idle_ns": sim["t_idle_ns"], "populations": sim["populations"][i * n:(i + 1) * n],
                            "channel_out": sim["channel_out"][i * n:(i + 1) * n]})
        if log is not None:
            log(f"repeats {start} ... {stop - 1} simulated")
    return results
