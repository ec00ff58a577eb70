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

COLUMNS = ["layer", "family", "theta", "tg_ns", "group", "case", "value", "delta_error_MHz", "max_P2b",
           "gate_error", "delta_low_MHz", "delta_high_MHz"]
THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
FAMILY_COLORS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"]  # in the table's family order
THETA_MARKERS = {"pi": "o", "pi/2": "s"}
FLOOR = 1e-12  # values below are drawn at the floor (log axes)


def case_label(row) -> str:
    """Axis label of a case: perturbations with their sign, AWG cases by name."""
    if row["case"] == "delta":
        return f"δ {row['value']:+g} MHz"
    if row["case"] == "amplitude":
        return f"A {100 * row['value']:+g} %"
    return {"qb_noise": "Q_b noise", "zoh": "ZOH", "lowpass": "low-pass", "all": "all"}.get(row["case"], row["case"])


def figure_frame(table: pd.DataFrame, scan: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows (:data:`COLUMNS`) from results/tables/robustness.csv and the delta-error scan."""
    cases = table[table.group != "width"].assign(layer="case")
    widths = table[table.group == "width"].assign(layer="width")
    frame = pd.concat([scan.assign(layer="scan"), cases, widths], ignore_index=True)
    for col in COLUMNS:
        if col not in frame:
            frame[col] = np.nan
    return frame[COLUMNS]


def plot_robustness(frame: pd.DataFrame, max_P2b: float, delta_error_MHz: float):
    """(a, b) max_phi P2b against the delta error for pi and pi/2; (c, d) max_phi P2b and gate error per case."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    families = list(dict.fromkeys(frame.family.dropna()))
    colors = {f: FAMILY_COLORS[i % len(FAMILY_COLORS)] for i, f in enumerate(families)}
    scan, cases = frame[frame.layer == "scan"], frame[frame.layer == "case"]
    tgs = sorted(frame.tg_ns.dropna().unique())
    styles = dict(zip(tgs, ["-", "--", ":", "-."] * len(tgs)))
    for ax, theta in zip(axes[0], ["pi", "pi/2"]):
        for (family, tg), part in scan[scan.theta == theta].groupby(["family", "tg_ns"], sort=False):
            ax.semilogy(part.delta_error_MHz, np.maximum(part.max_P2b, FLOOR), color=colors[family],
                        ls=styles[tg], lw=1.2, label=f"{family}, $t_g$ = {tg:g} ns")
        ax.axhline(max_P2b, color="k", lw=0.8, ls=":")
        ax.axvspan(-delta_error_MHz, delta_error_MHz, color="0.9", zorder=0)
        ax.set(xlabel="δ error / 2π (MHz)", ylabel=r"$\max_\varphi P_2^b$",
               title=f"({'ab'[theta == 'pi/2']}) {THETA_LABELS[theta]} pulses")
    axes[0, 0].legend(fontsize=6, ncol=2)
    labels = list(dict.fromkeys(case_label(r) for _, r in cases.iterrows()))
    x = {label: i for i, label in enumerate(labels)}
    series = list(cases.groupby(["family", "theta", "tg_ns"], sort=False))
    for k, ((family, theta, tg), part) in enumerate(series):
        offset = 0.6 * (k / max(len(series) - 1, 1) - 0.5)
        xs = [x[case_label(r)] + offset for _, r in part.iterrows()]
        for ax, column in zip(axes[1], ["max_P2b", "gate_error"]):
            ax.scatter(xs, np.maximum(part[column], FLOOR), s=10, color=colors[family], marker=THETA_MARKERS[theta],
                       alpha=0.4 + 0.6 * tgs.index(tg) / max(len(tgs) - 1, 1),
                       label=f"{family} {theta}" if tg == tgs[-1] else None)
    for ax, ylabel, letter in zip(axes[1], [r"$\max_\varphi P_2^b$", r"gate error $1 - F$"], "cd"):
        ax.set_yscale("log")
        ax.set_xticks(range(len(labels)), labels, rotation=90, fontsize=6.5)
        ax.set(ylabel=ylabel, title=f"({letter}) per case (shade: $t_g$ = {', '.join(f'{t:g}' for t in tgs)} ns)")
    axes[1, 0].axhline(max_P2b, color="k", lw=0.8, ls=":")
    axes[1, 0].legend(fontsize=6)
    fig.tight_layout()
    return fig
