"""Figure ``rb_leakage_rates``: every RB fit's EPS and asymptote against the exact values of its gate set.

Left: EPS of the paper's leakage form (Epstein et al.) and of the stage's selected fit against
eps_exact = (1 - |lambda_dep|) / 2 (the value the fit would return if it identified alpha exactly),
95 % bootstrap intervals; the diagonal is agreement. Right: the fitted asymptote A against the
averaged channel's A_predicted. One t_g and Pauli set; every t_b of every case.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

# (target, mode, other envelope, other parameters) -> label, colour
GROUPS = [(("qb", "alternating", "drag", None), r"$Q_b$, $Q_a$ DRAG", "#d62728"),
          (("qb", "alternating", "wahwah", None), r"$Q_b$, $Q_a$ Wah-Wah", "#2ca02c"),
          (("qa", "alternating", None, None), r"$Q_a$ alternating", "#ff7f0e"),
          (("qb", "standard", None, None), r"$Q_b$ standard", "#1f77b4"),
          (("qa", "standard", None, None), r"$Q_a$ standard", "#9467bd")]
MODEL_MARKERS = {"leakage": ("o", "paper's leakage form"), "selected": ("s", "selected fit")}


def _group(row) -> str:
    for (target, mode, other, _), label, _ in GROUPS:
        if row.target == target and row["mode"] == mode and (other is None or row.other_envelope == other):
            return label
    return "other"


def frame(table: pd.DataFrame, tg_ns: float, pauli_set: str) -> pd.DataFrame:
    """Tidy rows of the figure: case group, t_s, estimator (leakage or selected) and its fitted and exact values."""
    sel = table[np.isclose(table.tg_ns, tg_ns) & (table.pauli_set == pauli_set)]
    parts = [sel[sel.model == "leakage"].assign(estimator="leakage"), sel[sel.selected].assign(estimator="selected")]
    out = pd.concat(parts, ignore_index=True)
    out.insert(0, "group", [_group(r) for _, r in out.iterrows()])
    cols = ["group", "target", "mode", "target_envelope", "target_parameters", "other_envelope", "other_parameters",
            "pauli_set", "tg_ns", "ts_ns", "estimator", "model", "eps", "eps_ci_low", "eps_ci_high", "eps_exact",
            "eps_of_exact_decay", "A", "A_predicted", "L1", "L2"]
    return out[cols]


def plot(data: pd.DataFrame):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(7.4, 3.3))
    colours = {label: c for _, label, c in GROUPS}
    for (group, est), d in data.groupby(["group", "estimator"], sort=False):
        marker, _ = MODEL_MARKERS[est]
        c = colours.get(group, "0.5")
        face = c if est == "leakage" else "none"
        err = np.abs(np.stack([d.eps - d.eps_ci_low, d.eps_ci_high - d.eps]))
        ax.errorbar(d.eps_exact, d.eps, yerr=err, fmt=marker, ms=3, mfc=face, mec=c, ecolor=c, elinewidth=0.6,
                    label=group if est == "leakage" else None)
        bx.plot(d.A_predicted, d.A, marker, ms=3, mfc=face, mec=c)
    lo = max(1e-4, 0.5 * min(data.eps_exact.min(), data.eps.clip(lower=1e-5).min()))
    hi = 1.5 * max(data.eps_exact.max(), data.eps_ci_high.max())
    ax.plot([lo, hi], [lo, hi], "k-", lw=0.6)
    ax.set(xscale="log", yscale="log", xlim=(lo, hi), ylim=(lo, hi), xlabel=r"exact $(1-|\lambda_{dep}|)/2$",
           ylabel="fitted EPS")
    bx.plot([1 / 3, 0.55], [1 / 3, 0.55], "k-", lw=0.6)
    bx.set(xlabel=r"$A$ predicted by the averaged channel", ylabel=r"fitted $A$")
    for m, (marker, label) in MODEL_MARKERS.items():
        ax.plot([], [], marker, color="0.3", mfc="0.3" if m == "leakage" else "none", label=label)
    ax.legend(frameon=False, fontsize=6.5, loc="upper left")
    r = data.iloc[0]
    fig.suptitle(f"RB fits against the gate set's exact values, $t_g$ = {r.tg_ns:g} ns, {r.pauli_set} Pauli set",
                 fontsize=8)
    fig.tight_layout()
    return fig
