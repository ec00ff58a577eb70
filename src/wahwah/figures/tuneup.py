"""Figure ``tuneup``: the pulse tune-up staircase (supplement, "Pulse tuning") in readout voltages.

Rows: Q_a 0-1, Q_a 1-2, Q_b 0-1, Q_b 1-2 tune-up; columns: <V_I>, <V_Q> (every variant, the
ideal staircase grey) and the deviation from the ideal staircase along its axis (the
voltage projected on the line from the lower to the upper level, 0 and 1 there) for the
calibrated pulses and the beta variants, whose footprint is small against A_theta's.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.experiments.readout import TUNEUP_PAIRS

NAMES = {"qa": "$Q_a$", "qb": "$Q_b$"}
TRANSITION_LABEL = {"0-1": r"0$\leftrightarrow$1", "1-2": r"1$\leftrightarrow$2 (after $R_{x,01}(\pi)$)"}
VARIANT_STYLE = {
    "calibrated": {"color": "k", "lw": 1.4, "label": "calibrated"},
    "A_high": {"color": "#d62728", "lw": 0.9, "ls": "--", "label": r"$A_\theta$ +"},
    "A_low": {"color": "#1f77b4", "lw": 0.9, "ls": "--", "label": r"$A_\theta$ $-$"},
    "beta_high": {"color": "#ff7f0e", "lw": 0.9, "ls": "-.", "label": r"$\beta$ +"},
    "beta_low": {"color": "#2ca02c", "lw": 0.9, "ls": "-.", "label": r"$\beta$ $-$"},
}
KEYS = ["transmon", "transition", "variant", "index"]


def plot_frame(data: pd.DataFrame) -> pd.DataFrame:
    """The tune-up table plus rows ``quadrature = 'axis'``: voltages projected on the staircase axis.

    axis = (V - V_low) . (V_high - V_low) / |V_high - V_low|^2, V_low and V_high the ideal voltages
    of the staircase's lower and upper level (0 and 1 on this axis).
    """
    out = [data]
    for _, d in data.groupby(["transmon", "transition"], sort=False):
        i_rows = d[d.quadrature == "I"].set_index(KEYS).sort_index()
        q_rows = d[d.quadrature == "Q"].set_index(KEYS).sort_index()
        cal = i_rows.xs("calibrated", level="variant")
        ideal = np.column_stack([cal.V_ideal, q_rows.xs("calibrated", level="variant").V_ideal])
        v_low, v_high = ideal[cal.ideal.to_numpy() == 0.0][0], ideal[cal.ideal.to_numpy() == 1.0][0]
        step = v_high - v_low
        rows = i_rows.copy()
        for c in ("V_ideal", "V_mean", "V_sampled"):
            v = np.column_stack([i_rows[c].to_numpy(), q_rows[c].to_numpy()])
            rows[c] = (v - v_low) @ step / (step @ step)
        rows["quadrature"] = "axis"
        out.append(rows.reset_index()[data.columns])
    return pd.concat(out, ignore_index=True)


def plot(data: pd.DataFrame):
    """4 x 3 panels (see module docstring) from :func:`plot_frame`'s table."""
    panels = [(k, tr) for k in ("qa", "qb") for tr in TRANSITION_LABEL
              if ((data.transmon == k) & (data.transition == tr)).any()]
    fig, axes = plt.subplots(len(panels), 3, figsize=(10.5, 2.0 * len(panels) + 0.6), sharex=True, squeeze=False)
    x = np.arange(len(TUNEUP_PAIRS))
    for row, (k, tr) in enumerate(panels):
        d = data[(data.transmon == k) & (data.transition == tr)]
        for col, quad in enumerate(("I", "Q", "axis")):
            ax = axes[row, col]
            q = d[d.quadrature == quad]
            ideal = q[q.variant == "calibrated"].sort_values("index")
            ax.step(x, ideal.V_ideal if quad != "axis" else 0 * x, where="mid", color="0.6", lw=2.5, alpha=0.5,
                    label="ideal")
            for variant, style in VARIANT_STYLE.items():
                if quad == "axis" and variant.startswith("A_"):
                    continue
                v = q[q.variant == variant].sort_values("index")
                if v.empty:
                    continue
                y = v.V_mean - v.V_ideal if quad == "axis" else v.V_mean
                ax.plot(x, y, marker="o", ms=2.0, **style)
                if variant == "calibrated":
                    ys = v.V_sampled - v.V_ideal if quad == "axis" else v.V_sampled
                    ax.plot(x, ys, "x", ms=3.5, color="k", mew=0.7, label=f"calibrated, {int(v.shots.iloc[0])} shots")
            for edge in (4.5, 16.5):
                ax.axvline(edge, color="0.85", lw=0.6, zorder=0)
            if col < 2:
                ax.set_ylabel(rf"$\langle V_{quad}\rangle$ (probe units)")
            else:
                ax.axhline(0.0, color="0.6", lw=0.6)
                ax.set_ylabel("deviation along staircase\naxis (fraction of a step)")
            ax.set_title(f"{NAMES[k]} {TRANSITION_LABEL[tr]}", fontsize=8)
    for ax in axes[-1]:
        ax.set_xticks(x)
        ax.set_xticklabels(TUNEUP_PAIRS, rotation=90, fontsize=5.5, family="monospace")
        ax.set_xlabel("pulse pair (capital: $\\pi$, lower case: $\\pi/2$)", fontsize=7)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=len(labels), frameon=False, fontsize=7)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / (2.0 * len(panels) + 0.6)))
    return fig
