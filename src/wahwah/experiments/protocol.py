"""The paper's RB protocol run again and again with fresh seeds (issue 19, §2): the virtual experiment.

One repeat is the supplement's "Pulse randomization" literally (``experiments.rb_sequences``):
``trains`` pi/2 trains (+-x, +-y, equal probabilities) spanning ``span_us``, each interleaved
with ``randomisations`` Pauli trains of the 5-element set the experiment used (or the 7-element
"proper" one), the stage's N grid, the target's fidelity to its ideal final level read out with
``shots`` single shots per sequence and data point (readout-corrected: binomial noise on the
true fidelity). Every repeat draws new trains and Paulis from its own seed; all repeats of a case
are simulated at once (the engine batches sequences), only the target transmon (each evolves on
its own).
"""

from __future__ import annotations

import numpy as np

from wahwah.experiments.rb import Case, data_points, qb_baseline_case, simulate_rb
from wahwah.experiments.rb_sequences import PAULI_SETS, Sequences, draw_sequences, n_max_for

# Case name -> (target, the paper's EPS, the paper's estimator); the case of each is ``protocol_case``.
PROTOCOL_CASES = {
    "qb_alternating_drag": ("qb", 0.05, "leakage"),  # Fig. 3b: "~5 %", A = 0.33 +- 0.02
    "qb_alternating_wahwah_paper": ("qb", 0.009, "standard"),  # abstract: 0.8-1.0 % (Table S3 pulses)
    "qb_alternating_wahwah_optimised": ("qb", 0.009, "standard"),
    "qb_standard": ("qb", 0.004, "standard"),  # Fig. 3b: minimal 0.4 %
    "qa_standard": ("qa", 0.004, "standard"),  # Fig. 3c: minimal 0.4 %
}


def protocol_case(name: str, drag_parameters: str) -> tuple[Case, str]:
    """(the RB case, its target) of a ``PROTOCOL_CASES`` name (Q_a's pulses first in alternating RB)."""
    qb = qb_baseline_case(drag_parameters)
    if name == "qb_standard":
        return qb, "qb"
    if name == "qa_standard":
        return Case("standard", (("qa", "drag", drag_parameters),)), "qa"
    qa = ("qa", "drag", drag_parameters) if name == "qb_alternating_drag" else ("qa", "wahwah", name.rsplit("_", 1)[1])
    return Case("alternating", (qa, qb.drives[0])), "qb"


def repeat_seed(seed: int, repeat: int, transmon: str, pauli_set: str) -> int:
    """An independent seed per repeat, transmon and Pauli set."""
    keys = [seed, repeat, ("qa", "qb").index(transmon), list(PAULI_SETS).index(pauli_set)]
    return int(np.random.SeedSequence(keys).generate_state(1)[0])


def repeated_sequences(transmon: str, pauli_set: str, n_max: int, trains: int, randomisations: int, seed: int,
                       repeats: int) -> Sequences:
    """``repeats`` fresh draws of the protocol's trains x randomisations sequences, stacked (repeat-major)."""
    draws = [draw_sequences(transmon, pauli_set, n_max, trains, randomisations, repeat_seed(seed, r, transmon,
                                                                                           pauli_set))
             for r in range(repeats)]
    arrays = {k: np.concatenate([getattr(d, k) for d in draws]) for k, v in draws[0].__dict__.items()
              if isinstance(v, np.ndarray)}
    return Sequences(transmon, pauli_set, **arrays)


def read_out(fidelity: np.ndarray, shots: int, rng: np.random.Generator) -> np.ndarray:
    """Readout-corrected fidelities from ``shots`` single shots each: binomial(shots, F) / shots."""
    return rng.binomial(shots, np.clip(fidelity, 0.0, 1.0)) / shots


def run_protocol(system, case: Case, target: str, pulses: dict, compensation: dict, pauli_set: str, tg_ns: float,
                 tb_ns: float, rb: dict, repeats: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(data points N (m,), true fidelities (repeats, S, m)) of ``repeats`` virtual experiments of a case.

    ``pulses[(carrier, envelope, parameters)]``: PulsePair; ``rb``: the config's rb section (span,
    trains, randomisations, data points).
    """
    n_max = n_max_for(1e3 * rb["span_us"], tg_ns, tb_ns)
    seqs = {c: repeated_sequences(c, pauli_set, n_max, rb["trains"], rb["randomisations"], seed, repeats)
            for c in case.carriers}
    points = data_points(n_max, rb["data_points"])
    result = simulate_rb(system, seqs, {d[0]: pulses[d] for d in case.drives}, tb_ns, points, compensation,
                         order=case.carriers, transmons=(target,))
    f = result.fidelity(target)
    return result.n_pi2, f.reshape(repeats, -1, f.shape[-1])
