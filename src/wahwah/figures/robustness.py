"""Robustness and AWG realism (beyond the paper): P2b against the delta error, and each case's cost.

The figure's tidy frame (:func:`figure_frame`) holds everything plotted: ``layer`` = ``scan``
(max_phi P2b against the delta error, per family, theta and t_g), ``case`` (max_phi P2b and
gate error of each perturbation and AWG case) and ``width`` (the delta-error range with
max_phi P2b below the threshold).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Patch

from wahwah.figures.style import panel_letter, typeset

COLUMNS = ["layer", "family", "theta", "tg_ns", "group", "case", "value", "delta_error_MHz", "max_P2b",
           "gate_error", "delta_low_MHz", "delta_high_MHz"]
THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
FAMILY_COLORS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"]  # in the table's family order
FAMILY_LABELS = {"drag": "DRAG", "wahwah": "Wah-Wah (optimised)", "optimal": "optimal control"}
THETA_MARKERS = {"pi": "o", "pi/2": "s"}
FLOOR = 1e-12  # values below are drawn at the floor (log axes)
OPTIMISER_FLOOR = 1e-7  # below: exact cancellations to the optimisers' resolution, no trend (as figure speed_limit)
FLOOR_STYLE = {"facecolor": "0.97", "edgecolor": "0.8", "hatch": "////", "lw": 0, "zorder": 0}


def case_label(row) -> str:
    """Axis label of a case: perturbations with their sign and size, AWG cases with their setting."""
    case, value = row["case"], row["value"]
    if case == "delta":
        return f"δ error {value:+g} MHz"
    if case == "amplitude":
        return f"$A_\\theta$ {100 * value:+g} %"
    if case == "qb_noise":
        return f"$Q_b$ noise, {value:.2g} MHz rms"
    if case.startswith("bits"):
        return f"{case[4:]}-bit DAC"
    return {"nominal": "nominal", "analytic": "analytic (no AWG)", "zoh": f"zero-order hold {value:g} GS/s",
            "lowpass": f"low-pass {value:g} MHz", "all": f"AWG: all, {value:g} bits"}.get(case, case)


def figure_frame(table: pd.DataFrame, scan: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows (:data:`COLUMNS`) from results/tables/robustness.csv and the delta-error scan."""
    cases = table[table.group != "width"].assign(layer="case")
    widths = table[table.group == "width"].assign(layer="width")
    frame = pd.concat([scan.assign(layer="scan"), cases, widths], ignore_index=True)
    for col in COLUMNS:
        if col not in frame:
            frame[col] = np.nan
    return frame[COLUMNS]


def _floor_band(ax, bottom: float) -> None:
    ax.axhspan(bottom, OPTIMISER_FLOOR, **FLOOR_STYLE)


def plot_robustness(frame: pd.DataFrame, max_P2b: float, delta_error_MHz: float):
    """(a, b) max_phi P2b against the delta error for pi and pi/2; (c, d) max_phi P2b and gate error per case.

    Colour: the family; line style (a, b) and shade (c, d): t_g; marker: theta. Grey band: below
    :data:`OPTIMISER_FLOOR`, where the optimised families' values are set by their optimisers'
    resolution (they scatter between cases and t_g without a trend).
    """
    fig, axes = plt.subplots(2, 2, figsize=(11.5, 7.8))
    families = list(dict.fromkeys(frame.family.dropna()))
    colors = {f: FAMILY_COLORS[i % len(FAMILY_COLORS)] for i, f in enumerate(families)}
    scan, cases = frame[frame.layer == "scan"], frame[frame.layer == "case"]
    tgs = sorted(frame.tg_ns.dropna().unique())
    styles = dict(zip(tgs, ["-", "--", ":", "-."] * len(tgs)))
    alphas = {tg: 0.35 + 0.65 * i / max(len(tgs) - 1, 1) for i, tg in enumerate(tgs)}
    bottom = max(FLOOR, min(np.nanmin(frame[c].to_numpy(float)) for c in ("max_P2b", "gate_error")) / 3)
    for ax, theta in zip(axes[0], ["pi", "pi/2"]):
        for (family, tg), part in scan[scan.theta == theta].groupby(["family", "tg_ns"], sort=False):
            ax.semilogy(part.delta_error_MHz, np.maximum(part.max_P2b, FLOOR), color=colors[family],
                        ls=styles[tg], lw=1.2)
        ax.axhline(max_P2b, color="k", lw=0.8, ls=":")
        ax.axvspan(-delta_error_MHz, delta_error_MHz, color="0.85", alpha=0.6, zorder=0)
        _floor_band(ax, bottom)
        ax.set(xlabel=r"$\delta$ error / $2\pi$ (MHz)", ylabel=r"$\max_\varphi P_2^b$",
               title=f"{THETA_LABELS[theta]} pulses, against a $\\delta$ error")
    labels = list(dict.fromkeys(case_label(r) for _, r in cases.iterrows()))
    x = {label: i for i, label in enumerate(labels)}
    series = list(cases.groupby(["family", "theta", "tg_ns"], sort=False))
    for k, ((family, theta, tg), part) in enumerate(series):
        offset = 0.6 * (k / max(len(series) - 1, 1) - 0.5)
        xs = [x[case_label(r)] + offset for _, r in part.iterrows()]
        for ax, column in zip(axes[1], ["max_P2b", "gate_error"]):
            ax.scatter(xs, np.maximum(part[column], FLOOR), s=10, color=colors[family], marker=THETA_MARKERS[theta],
                       alpha=alphas[tg])
    for ax, ylabel in zip(axes[1], [r"$\max_\varphi P_2^b$", r"gate error $1 - F$"]):
        ax.set_yscale("log")
        ax.set_xticks(range(len(labels)), labels, rotation=90, fontsize=7)
        ax.set(ylabel=ylabel, title="per perturbation and AWG case (nothing re-calibrated)")
        _floor_band(ax, bottom)
    axes[1, 0].axhline(max_P2b, color="k", lw=0.8, ls=":")
    for ax in axes.ravel():
        ax.set_ylim(bottom, 2.0)
        ax.title.set_fontsize(8)
    for ax, letter in zip(axes.ravel(), "abcd"):
        panel_letter(ax, letter)
    line = plt.Line2D
    family_keys = [line([], [], color=colors[f], lw=1.5, label=FAMILY_LABELS.get(f, typeset(f))) for f in families]
    common = [line([], [], color="k", lw=0.8, ls=":", label=f"threshold of the width, {max_P2b:g}"),
              Patch(**{k: v for k, v in FLOOR_STYLE.items() if k != "zorder"}, label=f"below $10^{{{np.log10(OPTIMISER_FLOOR):.0f}}}$: optimisers' floor, no trend")]
    top = [*family_keys, *[line([], [], color="0.3", ls=styles[tg], lw=1.2, label=f"$t_g$ = {tg:g} ns") for tg in tgs],
           Patch(color="0.85", alpha=0.6, label=f"$\\pm${delta_error_MHz:g} MHz: the cases' $\\delta$ error"), *common]
    low = [*family_keys, *[line([], [], ls="none", marker=m, color="0.3", ms=4, label=f"{THETA_LABELS[t]} pulses")
                           for t, m in THETA_MARKERS.items()],
           *[line([], [], ls="none", marker="o", color="0.3", alpha=alphas[tg], ms=4,
                  label=f"shade: $t_g$ = {tg:g} ns") for tg in tgs], *common]
    for ax, handles in ((axes[0, 1], top), (axes[1, 1], low)):
        ax.legend(handles=handles, frameon=False, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    return fig
