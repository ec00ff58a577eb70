"""The quantum speed limit (beyond the paper): shortest t_g of DRAG, Wah-Wah and optimal control vs delta.

The figure's tidy frame (:func:`limit_frame`) is results/tables/speed_limits.csv in plotting order
(``tg_min_ns`` NaN where no t_g of the grid meets: drawn as a triangle at the top).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.figures.style import panel_letter

THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
STYLE = {"drag": {"color": "#d62728", "marker": "s", "label": "DRAG"},
         "wahwah": {"color": "#1f77b4", "marker": "o", "label": "Wah-Wah (optimised)"},
         "optimal": {"color": "#2ca02c", "marker": "D", "label": "optimal control (as played)"}}
LINES = ["-", "--", "-.", ":"]  # one per threshold, loosest first


def limit_frame(table: pd.DataFrame) -> pd.DataFrame:
    """The speed-limits table in plotting order (theta, family, threshold, delta)."""
    return table.sort_values(["theta", "family", "threshold", "delta_MHz"], ignore_index=True)


def plot_quantum_speed_limit(frame: pd.DataFrame, tg_max_ns: float):
    """One panel per theta: shortest t_g against delta per family (colour, marker) and threshold (line style);
    dotted: 2 pi / |delta|; triangles above the grid: none up to ``tg_max_ns`` (one row per family, shifted
    left to right from the loosest to the strictest threshold, so that no mark hides another)."""
    thetas = [t for t in THETA_LABELS if t in set(frame.theta)]
    thresholds = sorted(frame.threshold.unique(), reverse=True)
    fig, axes = plt.subplots(1, len(thetas), figsize=(4.6 * len(thetas) + 2.6, 3.9), sharey=True, layout="constrained",
                             squeeze=False)
    top = tg_max_ns + 1.5
    span = max(frame.delta_MHz.max() - frame.delta_MHz.min(), 100.0)
    shift = {t: 0.015 * span * (k - (len(thresholds) - 1) / 2) for k, t in enumerate(thresholds)}  # MHz
    for ax, theta in zip(axes[0], thetas):
        sel = frame[frame.theta == theta]
        d = np.linspace(sel.delta_MHz.min(), sel.delta_MHz.max(), 1201)
        d = d[np.abs(d) > 1e3 / (top + 5)]
        for side in (d > 0, d < 0):
            ax.plot(d, np.where(side, 1e3 / np.abs(d), np.nan), ":", color="k", lw=1.2)
        for row, (env, style) in enumerate(STYLE.items()):
            for ls, threshold in zip(LINES, thresholds):
                g = sel[(sel.family == env) & (sel.threshold == threshold)]
                ax.plot(g.delta_MHz, g.tg_min_ns, ls=ls, marker=style["marker"], color=style["color"], ms=3, lw=1.1)
                none = g[~np.isfinite(g.tg_min_ns)]
                ax.plot(none.delta_MHz + shift[threshold], np.full(len(none), top + 0.9 * row), "^", mfc="none",
                        mec=style["color"], ms=4, ls="none")
        ax.set_ylim(0, top + 0.9 * len(STYLE) + 0.3)
        ax.set_xlabel(r"$\delta/2\pi = f_{12}^b - f_{01}^a$ (MHz)")
        ax.set_title(f"{THETA_LABELS[theta]} pulses", fontsize=9)
    for ax, letter in zip(axes[0], "abcd"):
        panel_letter(ax, letter)
    axes[0][0].set_ylabel(r"shortest $t_g$ (ns)")
    line = plt.Line2D
    handles = [line([], [], color=st["color"], marker=st["marker"], ms=3, lw=1.1, label=st["label"])
               for st in STYLE.values()]
    handles += [line([], [], color="0.3", ls=ls, lw=1.1, label=rf"$\max_\phi P_2^b$ and gate error $\leq$ {t:g}")
                for ls, t in zip(LINES, thresholds)]
    handles += [line([], [], color="k", ls=":", lw=1.2, label=r"speed limit $2\pi/|\delta|$"),
                line([], [], ls="none", marker="^", mfc="none", mec="0.3", ms=4,
                     label=f"none up to {tg_max_ns:g} ns (a row per family;\nleft to right: threshold as listed)")]
    fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    return fig
