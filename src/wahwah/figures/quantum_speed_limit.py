"""The quantum speed limit (beyond the paper): shortest t_g of DRAG, Wah-Wah and optimal control vs delta.

The figure's tidy frame (:func:`limit_frame`) is results/tables/speed_limits.csv in plotting order
(``tg_min_ns`` NaN where no t_g of the grid meets: drawn as a triangle at the top).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
STYLE = {"drag": {"color": "#d62728", "marker": "s", "label": "DRAG"},
         "wahwah": {"color": "#1f77b4", "marker": "o", "label": "Wah-Wah (optimised)"},
         "optimal": {"color": "#2ca02c", "marker": "D", "label": "optimal control (as played)"}}
LINES = ["-", "--", "-.", ":"]  # one per threshold, loosest first


def limit_frame(table: pd.DataFrame) -> pd.DataFrame:
    """The speed-limits table in plotting order (theta, family, threshold, delta)."""
    return table.sort_values(["theta", "family", "threshold", "delta_MHz"], ignore_index=True)


def plot_quantum_speed_limit(frame: pd.DataFrame, tg_max_ns: float):
    """One panel per theta: shortest t_g against delta per family (colour) and threshold (line style);
    dotted: 2 pi / |delta|; triangles at the top: none up to ``tg_max_ns``."""
    thetas = [t for t in THETA_LABELS if t in set(frame.theta)]
    thresholds = sorted(frame.threshold.unique(), reverse=True)
    fig, axes = plt.subplots(1, len(thetas), figsize=(4.6 * len(thetas), 3.9), sharey=True, layout="constrained",
                             squeeze=False)
    top = tg_max_ns + 1.5
    for ax, theta in zip(axes[0], thetas):
        sel = frame[frame.theta == theta]
        d = np.linspace(sel.delta_MHz.min(), sel.delta_MHz.max(), 1201)
        d = d[np.abs(d) > 1e3 / (top + 5)]
        ax.plot(d, np.where(d > 0, 1e3 / np.abs(d), np.nan), ":", color="k", lw=1.2, label=r"$2\pi/|\delta|$")
        ax.plot(d, np.where(d < 0, 1e3 / np.abs(d), np.nan), ":", color="k", lw=1.2)
        for env, style in STYLE.items():
            for ls, threshold in zip(LINES, thresholds):
                g = sel[(sel.family == env) & (sel.threshold == threshold)]
                ax.plot(g.delta_MHz, g.tg_min_ns, ls=ls, marker=style["marker"], color=style["color"], ms=3,
                        lw=1.1, label=f"{style['label']}, {threshold:g}")
                none = g[~np.isfinite(g.tg_min_ns)]
                ax.plot(none.delta_MHz, np.full(len(none), top), "^", mfc="none", mec=style["color"], ms=4,
                        ls="none")
        ax.set_ylim(0, top + 1)
        ax.set_xlabel(r"$\delta/2\pi = f_{12}^b - f_{01}^a$ (MHz)")
        ax.set_title(f"{THETA_LABELS[theta]} pulses", fontsize=9)
    axes[0][0].set_ylabel(r"shortest $t_g$ (ns)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], ls="none", marker="^", mfc="none", mec="0.3", ms=4))
    labels.append(f"none up to {tg_max_ns:g} ns")
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    fig.suptitle(r"shortest $t_g$ with $\max_\phi P_2^b$ and gate error $\leq$ threshold "
                 f"(thresholds {', '.join(f'{t:g}' for t in thresholds)}; triangles: none up to {tg_max_ns:g} ns)",
                 fontsize=8)
    return fig
