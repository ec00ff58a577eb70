"""Speed-limit map (beyond the paper): shortest t_g meeting the leakage and gate-error thresholds vs delta.

The figure's tidy frame (:func:`map_frame`) holds everything plotted, one row per mark:
``layer`` = ``shortest`` (per theta, delta, envelope: the shortest t_g that meets, NaN
where none does within the grid), ``drag_map`` (DRAG's max_phi P2b at every (delta,
t_g): the background) and ``bias_point`` (the paper's bias points at its operating t_g).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm

from wahwah.figures.style import panel_letter

THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
COLUMNS = ["layer", "theta", "delta_MHz", "envelope", "tg_ns", "max_P2b", "gate_error", "meets", "speed_limit_ns",
           "bias_point"]
STYLE = {"drag": {"color": "#d62728", "marker": "s", "ls": "--", "label": "DRAG"},
         "wahwah": {"color": "#1f77b4", "marker": "o", "ls": "-", "label": "Wah-Wah (optimised)"}}


def map_frame(table: pd.DataFrame, bias_deltas: dict[int, float], operating_tg_ns: float) -> pd.DataFrame:
    """Tidy rows (:data:`COLUMNS`) of the figure from the results table (results/tables/speed_limit_map.csv)."""
    first = (table.groupby(["theta", "delta_MHz", "envelope"], as_index=False)
             .agg(tg_ns=("shortest_tg_ns", "first"), speed_limit_ns=("speed_limit_ns", "first")))
    hit = table[table.is_shortest.astype(bool)][["theta", "delta_MHz", "envelope", "max_P2b", "gate_error"]]
    shortest = first.merge(hit, on=["theta", "delta_MHz", "envelope"], how="left")
    shortest["meets"] = np.isfinite(shortest.tg_ns)
    shortest["layer"] = "shortest"
    drag = table[table.envelope == "drag"][["theta", "delta_MHz", "envelope", "tg_ns", "max_P2b", "gate_error",
                                            "meets", "speed_limit_ns"]].assign(layer="drag_map")
    marks = pd.DataFrame([{"layer": "bias_point", "theta": theta, "delta_MHz": d, "tg_ns": operating_tg_ns,
                           "speed_limit_ns": 1e3 / abs(d), "bias_point": b}
                          for theta in table.theta.unique() for b, d in sorted(bias_deltas.items())])
    frame = pd.concat([shortest, drag, marks], ignore_index=True)
    for col in COLUMNS:
        if col not in frame:
            frame[col] = np.nan
    return frame[COLUMNS].sort_values(["layer", "theta", "envelope", "delta_MHz", "tg_ns"], ignore_index=True,
                                      na_position="first")


def plot_speed_limit_map(frame: pd.DataFrame, thresholds: dict, vmin: float = 1e-6):
    """One panel per theta: t_g against delta; background DRAG's max_phi P2b, curves the shortest t_g.

    Triangles at the top: no t_g of the grid meets. Dotted: the speed limit 2 pi / |delta|.
    Stars: the paper's bias points at its operating t_g.
    """
    thetas = [t for t in THETA_LABELS if t in set(frame.theta)]
    fig, axes = plt.subplots(1, len(thetas), figsize=(4.6 * len(thetas) + 1.0, 3.9), sharey=True,
                             layout="constrained", squeeze=False)
    drag = frame[frame.layer == "drag_map"]
    tg_lo, tg_hi = drag.tg_ns.min(), drag.tg_ns.max()
    top = tg_hi + 1.5
    image = None
    for ax, theta in zip(axes[0], thetas):
        sel = drag[drag.theta == theta]
        delta, tg = np.sort(sel.delta_MHz.unique()), np.sort(sel.tg_ns.unique())
        values = sel.pivot(index="tg_ns", columns="delta_MHz", values="max_P2b").loc[tg, delta].to_numpy()
        cmap = plt.get_cmap("Greys_r").copy()
        cmap.set_bad("0.6")
        image = ax.pcolormesh(delta, tg, np.ma.masked_invalid(np.clip(values, vmin, 1.0)), cmap=cmap, alpha=0.8,
                              norm=LogNorm(vmin=vmin, vmax=1.0), shading="nearest", rasterized=True)
        d = np.linspace(delta.min(), delta.max(), 1201)
        d = d[np.abs(d) > 1e3 / (top + 5)]
        limit = np.where(d < 0, np.nan, 1e3 / np.abs(d))
        ax.plot(d, limit, ":", color="k", lw=1.2, label=r"speed limit $2\pi/|\delta|$")
        ax.plot(d, np.where(d > 0, np.nan, 1e3 / np.abs(d)), ":", color="k", lw=1.2)
        short = frame[(frame.layer == "shortest") & (frame.theta == theta)]
        for env, style in STYLE.items():
            g = short[short.envelope == env].sort_values("delta_MHz")
            ax.plot(g.delta_MHz, g.tg_ns, ls=style["ls"], marker=style["marker"], color=style["color"], ms=3.5,
                    lw=1.2, label=f"{style['label']}: shortest $t_g$")
            none = g[~np.isfinite(g.tg_ns)]
            ax.plot(none.delta_MHz, np.full(len(none), top - 0.4 if env == "drag" else top), "^",
                    mfc="none", mec=style["color"], ms=4, ls="none")
        marks = frame[(frame.layer == "bias_point") & (frame.theta == theta)]
        for _, m in marks.iterrows():
            ax.axvline(m.delta_MHz, color="#2ca02c", lw=0.8, alpha=0.7)
            ax.text(m.delta_MHz, tg_lo - 0.6, f"{int(m.bias_point)}", color="#2ca02c", fontsize=7, va="top",
                    ha="center", fontweight="bold")
        ax.plot(marks.delta_MHz, marks.tg_ns, "*", color="#2ca02c", mec="k", mew=0.5, ms=10,
                label=f"paper: bias points (numbered), $t_g$ = {marks.tg_ns.iloc[0]:g} ns" if len(marks) else None)
        ax.set_xlim(delta.min() - 5, delta.max() + 5)
        ax.set_ylim(tg_lo - 1.5, top + 0.8)
        ax.set_xlabel(r"$\delta/2\pi = f_{12}^b - f_{01}^a$ (MHz)")
        ax.set_title(f"{THETA_LABELS[theta]} pulses", fontsize=9)
    axes[0][0].set_ylabel(r"$t_g$ (ns)")
    fig.colorbar(image, ax=axes[0].tolist(), label=r"DRAG $\max_\phi P_2^b$ (background)", shrink=0.8, pad=0.02)
    for ax, letter in zip(axes[0], "abcd"):
        panel_letter(ax, letter)
    handles, labels = axes[0][0].get_legend_handles_labels()
    for env, style in STYLE.items():
        handles.append(plt.Line2D([], [], ls="none", marker="^", mfc="none", mec=style["color"], ms=4))
        labels.append(f"{style['label']}: none meets up to {tg_hi:g} ns")
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    fig.suptitle(rf"shortest $t_g$ with $\max_\phi P_2^b \leq$ {thresholds['max_P2b']:g} and gate error $\leq$ "
                 rf"{thresholds['max_gate_error']:g} (triangles: none up to {tg_hi:g} ns)", fontsize=8)
    return fig
