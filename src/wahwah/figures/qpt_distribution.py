"""Figure ``qpt_distribution``: the paper's QPT comparison over repeated virtual experiments (issue 19, §4).

(a) F_gate(Q_a RB) - F_gate(true idle) of Q_b against t_i, from the paper's estimator (least squares):
the median over repeats (markers), their central 95 % (band), the exact model (dashed: the exact
process, averaged over every repeat's sequences) and the protocol's resolution (grey: the central
95 % of two independent true-idling measurements); the paper's "indistinguishable" is the zero line.
(b) The same for the Wah-Wah scenarios only. (c) Their difference averaged over the idle grid, one
histogram per scenario, with the exact value (dashed), zero (the paper, solid black); the legend
gives each scenario's median, central 95 % and the percentile at which zero falls.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from wahwah.analysis.qpt_distribution import GRID_MEAN
from wahwah.figures.style import panel_letter

COLORS = {("drag_rb", "calibrated"): "#d62728", ("drag_rb", "paper"): "#ff7f0e", ("wahwah_rb", "paper"): "#9467bd",
          ("wahwah_rb", "optimised"): "#2ca02c"}
LABELS = {("drag_rb", "calibrated"): r"$Q_a$ DRAG RB", ("drag_rb", "paper"): r"$Q_a$ DRAG RB (Table S3 $\beta$)",
          ("wahwah_rb", "paper"): r"$Q_a$ Wah-Wah RB (Table S3)", ("wahwah_rb", "optimised"): r"$Q_a$ Wah-Wah RB (optimised)"}
ESTIMATOR = "lsq"


def frame(dist: pd.DataFrame, summary: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows of the figure: every repeat's dF_gate (paper's estimator) per scenario and t_i (t_i = -1: the grid
    mean), beside the summary's exact value, null band and the percentile of zero."""
    d = dist[(dist.estimator == ESTIMATOR) & (dist.scenario != "true_idle")]
    keep = ["scenario", "parameters", "estimator", "t_idle_us", "dF_gate_exact", "null_q025", "null_q975",
            "sampling_percentile", "paper_dF_gate"]
    out = d[["scenario", "parameters", "estimator", "t_idle_us", "repeat", "dF_gate_vs_idle"]].merge(
        summary[keep], on=["scenario", "parameters", "estimator", "t_idle_us"], how="left")
    return out.sort_values(["scenario", "parameters", "t_idle_us", "repeat"]).reset_index(drop=True)


def _curves(ax, curve: pd.DataFrame, keys: list) -> None:
    """Median, central 95 % and exact dF against t_i (percent) of each scenario, the null band and zero."""
    null = curve.groupby("t_idle_us")[["null_q025", "null_q975"]].first().sort_index()
    ax.fill_between(null.index, 100 * null.null_q025, 100 * null.null_q975, color="0.8", lw=0)
    ax.axhline(0.0, color="k", lw=1.2)
    for k in keys:
        g = curve[(curve.scenario == k[0]) & (curve.parameters == k[1])].groupby("t_idle_us")
        q = g.dF_gate_vs_idle.quantile([0.025, 0.5, 0.975]).unstack()
        exact = g.dF_gate_exact.first()
        c = COLORS.get(k, "0.4")
        ax.fill_between(q.index, 100 * q[0.025], 100 * q[0.975], color=c, alpha=0.2, lw=0)
        ax.plot(q.index, 100 * q[0.5], "o-", color=c, ms=3, lw=1)
        ax.plot(exact.index, 100 * exact, "--", color=c, lw=1)
    ax.set_xlabel(r"idle time $t_i$ ($\mu$s)")
    ax.set_ylabel(r"$F_\mathrm{gate} - F_\mathrm{gate}^\mathrm{idle}$ (%)")


def plot(data: pd.DataFrame):
    fig, (ax, zx, hx) = plt.subplots(1, 3, figsize=(10.5, 3.3), gridspec_kw={"width_ratios": [1, 1, 1]})
    curve, grid = data[data.t_idle_us != GRID_MEAN], data[data.t_idle_us == GRID_MEAN]
    keys = list(dict.fromkeys(zip(data.scenario, data.parameters)))
    wah = [k for k in keys if k[0] == "wahwah_rb"]
    _curves(ax, curve, keys)
    ax.set_title("all scenarios", fontsize=8)
    panel_letter(ax, "a")
    _curves(zx, curve[curve.scenario == "wahwah_rb"], wah)
    zx.set_title(r"$Q_a$ Wah-Wah only", fontsize=8)
    panel_letter(zx, "b")
    g0 = grid.drop_duplicates(["scenario", "parameters"]).set_index(["scenario", "parameters"])
    shown = grid[grid.scenario == "wahwah_rb"]
    values = 100 * np.concatenate([shown.dF_gate_vs_idle, shown.dF_gate_exact, [0.0]])
    span = max(np.ptp(values), 0.05)
    bins = np.linspace(values.min() - 0.08 * span, values.max() + 0.08 * span, 40)
    if not g0.empty:
        hx.axvspan(100 * g0.null_q025.iloc[0], 100 * g0.null_q975.iloc[0], color="0.8", lw=0)
    for k in wah:
        g = grid[(grid.scenario == k[0]) & (grid.parameters == k[1])]
        c = COLORS.get(k, "0.4")
        hx.hist(100 * g.dF_gate_vs_idle, bins=bins, color=c, alpha=0.55, histtype="stepfilled")
        hx.axvline(100 * g.dF_gate_exact.iloc[0], color=c, ls="--", lw=1)
    hx.axvline(0.0, color="k", lw=1.2)
    hx.set_xlabel(r"$F_\mathrm{gate} - F_\mathrm{gate}^\mathrm{idle}$, mean over $t_i$ (%)")
    hx.set_ylabel("repeats")
    hx.set_title(r"$Q_a$ Wah-Wah, grid mean", fontsize=8)
    panel_letter(hx, "c")

    def label(k):
        if k not in g0.index:
            return LABELS.get(k, k)
        r = grid[(grid.scenario == k[0]) & (grid.parameters == k[1])].dF_gate_vs_idle
        m, lo, hi = (f"{100 * x:.2f}".replace("-", "\u2212") for x in (r.median(), r.quantile(0.025), r.quantile(0.975)))
        return (f"{LABELS.get(k, k)}: mean over $t_i$ {m} % [{lo}, {hi}];\n"
                f"  0 at percentile {g0.sampling_percentile.get(k, np.nan):.0f}")

    handles = [Patch(color=COLORS.get(k, "0.4"), alpha=0.55, label=label(k)) for k in keys]
    handles += [Line2D([], [], color="0.3", marker="o", ms=3, lw=1, label="median over repeats"),
                Patch(color="0.3", alpha=0.2, label="central 95 % of repeats"),
                Line2D([], [], color="0.3", ls="--", lw=1, label="exact model (no readout)"),
                Patch(color="0.8", label="protocol's resolution\n(idle vs idle, central 95 %)"),
                Line2D([], [], color="k", lw=1.2, label='paper: "indistinguishable"')]
    hx.legend(handles=handles, frameon=False, fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    n = int(data.repeat.max()) + 1 if len(data) else 0
    fig.suptitle(f"QPT of idling $Q_b$ repeated with fresh seeds ({n} repeats, least squares)", fontsize=8)
    fig.tight_layout()
    return fig
