"""Typeset labels of the figures (issue 22 §1: no code names on axes and legends)."""

from __future__ import annotations

import pandas as pd
import pytest

from wahwah.analysis.predictions import HELD_OUT
from wahwah.experiments.observables import OBSERVABLES
from wahwah.experiments.robustness import awg_cases
from wahwah.figures.inference import quantity_label
from wahwah.figures.robustness import case_label


@pytest.mark.parametrize("name", [*OBSERVABLES, *HELD_OUT])
def test_every_prediction_quantity_has_typeset_words(name):
    """Each quantity of the inference and prediction tables matches a pattern (no code name left)."""
    label = quantity_label(name)
    plain = "".join(part for i, part in enumerate(label.split("$")) if i % 2 == 0)  # outside math
    assert "_" not in plain and not any(w in plain for w in ("drag", "wahwah", "qb", "qa", "pi2", "eps")), label


def test_labels_name_the_other_transmon_and_the_fit():
    assert quantity_label("phase_qb_wahwah_pi_deg") == r"$Q_b$ phase per $Q_a$ Wah-Wah $\pi$ (deg)"
    assert quantity_label("rb_qb_alt_drag_eps_leakage").endswith("EPS (leakage fit)")
    assert quantity_label("beta_qa_drag_tg24_ns") == r"$\beta$ of $Q_a$ DRAG, $t_g$ = 24 ns (ns)"


def test_robustness_cases_are_labelled_with_their_setting():
    settings = {"awg": {"sample_rate_GSps": None, "filter": "first_order", "bandwidth_MHz": 100.0, "bits": [8, 12],
                        "full_scale_MHz": None}}
    labels = {name: case_label(pd.Series({"case": name, "value": value}))
              for name, (_, value, _) in awg_cases(settings, 1.0).items()}
    assert labels == {"analytic": "analytic (no AWG)", "zoh": "zero-order hold 1 GS/s", "lowpass": "low-pass 100 MHz",
                      "bits8": "8-bit DAC", "bits12": "12-bit DAC", "all": "AWG: all, 8 bits"}
    assert case_label(pd.Series({"case": "delta", "value": -5.0})) == "δ error -5 MHz"
    assert case_label(pd.Series({"case": "amplitude", "value": 0.02})) == r"$A_\theta$ +2 %"
