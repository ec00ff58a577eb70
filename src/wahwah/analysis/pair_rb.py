"""The held-out RB numbers on the coupled pair (issue 20 §2): the predictive stage's estimator on the pair
engine's decays (:mod:`wahwah.experiments.pair_rb`), and their columns in the model-comparison table.

Engines of ``results/inference/model_comparison/{model}_pair_rb.csv`` (column ``engine``): ``pair`` (the
model's device with its J), ``pair_J0`` (the same parameters with J = 0: the product limit, at the pair
engine's Markovian noise). Their difference is what the exchange J does to a number.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit

from wahwah.analysis.predictions import (HELD_OUT, SELECTION, HeldOut, eps_rows, first, held_out_models,
                                        held_out_values)
from wahwah.analysis.rb import select_case

# the held-out RB numbers the pair engine predicts (QPT stays the product engine's)
PAIR_QUANTITIES = ("rb_qb_alt_drag_eps", "rb_qb_alt_drag_eps_leakage", "rb_qb_alt_drag_A", "rb_qb_alt_wahwah_eps",
                   "rb_qa_alt_wahwah_eps", "rb_qb_alt_wahwah_A", "rb_qb_baseline_eps", "rb_qa_baseline_eps")
ENGINES = ("pair", "pair_J0")
_NO_QPT = pd.DataFrame(columns=["scenario", "t_idle_ns", "F_gate", "F1", "F2", "P_leak"])


def pair_rb_values(decays: pd.DataFrame, intercept_points: int) -> dict[str, float]:
    """:data:`PAIR_QUANTITIES` from mean decays (rows of ``predictive.rb_decays``), as the predictive stage fits
    them, and the alternating-DRAG EPS of Q_b of each fitted model (``rb_qb_alt_drag_eps_<model>``): the
    selection between the amplitude-free families can flip between two nearby models, so a shift of the
    selected value alone may be the selection's, not the physics'."""
    eps = eps_rows(decays, held_out_models)
    values = held_out_values(eps, _NO_QPT, intercept_points)
    out = {q: values[q] for q in PAIR_QUANTITIES}
    alt = select_case(eps, "qb", "alternating", "drag", "drag")
    for model in SELECTION:
        out[f"rb_qb_alt_drag_eps_{model}"] = first(alt[alt.model == model])
    for other in ("drag", "wahwah"):
        sel = select_case(decays, "qb", "alternating", "drag", other).sort_values("n_pi2")
        out[f"rb_qb_alt_{other}_L1"] = leakage_per_step(sel.n_pi2.to_numpy(float), sel.P2_target_mean.to_numpy(float))
    return out


def leakage_per_step(n: np.ndarray, p2: np.ndarray) -> float:
    """Leakage rate L1 per step from the mean leaked population P2(N) = P_inf (1 - lambda^N), lambda = 1 - L1 - L2
    (rate equations of a leaking two-level subspace, Wood & Gambetta 2018): L1 = P_inf (1 - lambda). Not an
    estimator the paper could use (it reads no P2 in RB); nan without leakage to fit."""
    if len(n) < 3 or np.nanmax(p2) < 1e-9:
        return float("nan")
    try:
        (p_inf, lam), _ = curve_fit(lambda x, a, b: a * (1 - b**x), n, p2, p0=(max(p2.max(), 1e-6), 0.9),
                                    bounds=([0.0, 0.0], [1.0, 1.0]))
    except RuntimeError:  # no convergence (a few flat points, as in a smoke run)
        return float("nan")
    return float(p_inf * (1 - lam))


def paper(quantity: str) -> HeldOut:
    """The paper's value of a quantity (a per-model alternating-DRAG EPS: the selected one's; L1: not quoted)."""
    if quantity.endswith("_L1"):
        return HeldOut(float("nan"), float("nan"), "1", "", "leakage per step (not quoted)")
    return HELD_OUT.get(quantity, HELD_OUT["rb_qb_alt_drag_eps"])


def pair_rb_rows(model: str, engine: str, j_MHz: float, values: dict[str, float]) -> list[dict]:
    """Tidy rows (one per quantity) of one model and engine, with the paper's value and sd."""
    return [{"model": model, "engine": engine, "bus_coupling_MHz": j_MHz, "quantity": q, "value": v,
             "paper": paper(q).paper, "paper_sd": paper(q).paper_sd} for q, v in values.items()]


def join_pair_columns(table: pd.DataFrame, pair: pd.DataFrame) -> pd.DataFrame:
    """``table`` (model_comparison.csv) with new columns ``pair_<q>`` and ``pair_J0_<q>`` (each engine's value) and
    ``pair_J_shift_<q>`` (their difference) per quantity; models without pair rows get nan. Existing columns stay."""
    if pair.empty:
        return table
    wide = pair.pivot_table(index="model", columns=["engine", "quantity"], values="value", aggfunc="first")
    cols = {}
    for q in dict.fromkeys(pair.quantity):
        for engine in ENGINES:
            cols[f"{engine}_{q}"] = wide.get((engine, q))
        if cols[f"pair_{q}"] is not None and cols[f"pair_J0_{q}"] is not None:
            cols[f"pair_J_shift_{q}"] = cols[f"pair_{q}"] - cols[f"pair_J0_{q}"]
    new = pd.DataFrame({k: v for k, v in cols.items() if v is not None}).reset_index()
    clash = set(new.columns) & set(table.columns) - {"model"}
    if clash:
        raise ValueError(f"pair columns already in the table: {sorted(clash)}")
    return table.merge(new, on="model", how="left")
