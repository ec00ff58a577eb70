"""Chip map (beyond the paper): the frequency plan of a chip with its collisions, and leakage matrices per family.

The figure's tidy frame (:func:`map_frame`, from results/chip/collisions.csv at one theta) holds
everything plotted, one row per mark: ``layer`` = ``level`` (each transmon's 0-1 and 1-2
transition, GHz), ``neighbour`` (a spectator's transition within the window of a drive's carrier:
delta, endangered), ``leakage`` (drive x spectator: max over phi of the spectator's P2 for each
family: DRAG, the single-spectator Wah-Wah designed for the drive's worst neighbour, the
multi-modulation Wah-Wah and the optimal pulse designed for every spectator; NaN where the
family was not designed because nobody is endangered).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm

COLUMNS = ["layer", "theta", "drive", "spectator", "transition", "f_GHz", "carrier_GHz", "delta_MHz", "in_window",
           "endangered", "family", "design", "max_P2"]
FAMILY_LABELS = {"drag": "DRAG", "wahwah": "Wah-Wah for the worst neighbour",
                 "wahwah_multi": "multi-modulation Wah-Wah", "optimal": "optimal (all spectators)"}


def _worst_neighbour_design(rows: pd.DataFrame) -> str | None:
    """The single-spectator Wah-Wah of a drive's worst neighbour (DRAG's largest P2 among the endangered)."""
    drag = rows[(rows.family == "drag") & rows.endangered.astype(bool)]
    if drag.empty:
        return None
    return f"wahwah[{drag.sort_values('max_P2').spectator.iloc[-1]}]"


def map_frame(table: pd.DataFrame, theta: str) -> pd.DataFrame:
    """Tidy rows (:data:`COLUMNS`) of the figure from the collision table at ``theta``."""
    t = table[table.theta == theta]
    out = []
    levels = {}
    for _, r in t[t.family == "drag"].iterrows():
        levels[(r.drive, "01")] = r.carrier_GHz
        near = [tr for tr in ("01", "12") if r[f"in_window_{tr}"]]
        closest = min(near, key=lambda tr: abs(r[f"delta_{tr}_MHz"])) if near else None
        for tr in ("01", "12"):
            levels[(r.spectator, tr)] = r.carrier_GHz + r[f"delta_{tr}_MHz"] * 1e-3
            if tr in near:
                out.append({"layer": "neighbour", "drive": r.drive, "spectator": r.spectator, "transition": tr,
                            "f_GHz": levels[(r.spectator, tr)], "carrier_GHz": r.carrier_GHz,
                            "delta_MHz": r[f"delta_{tr}_MHz"], "in_window": True,
                            "endangered": bool(r.endangered) and tr == closest})
    out += [{"layer": "level", "spectator": k, "transition": tr, "f_GHz": f} for (k, tr), f in sorted(levels.items())]
    for drive, rows in t.groupby("drive", sort=False):
        worst = _worst_neighbour_design(rows)
        for family in FAMILY_LABELS:
            mine = rows[rows.design == worst] if family == "wahwah" else rows[rows.family == family]
            for s in rows.spectator.unique():
                hit = mine[mine.spectator == s]
                drag = rows[(rows.family == "drag") & (rows.spectator == s)]
                out.append({"layer": "leakage", "drive": drive, "spectator": s, "family": family,
                            "design": hit.design.iloc[0] if len(hit) else None,
                            "max_P2": float(hit.max_P2.iloc[0]) if len(hit) else np.nan,
                            "endangered": bool(drag.endangered.iloc[0])})
    frame = pd.DataFrame(out)
    frame["theta"] = theta
    for col in COLUMNS:
        if col not in frame:
            frame[col] = np.nan
    return frame[COLUMNS]


def plot_chip_map(frame: pd.DataFrame, endangered_P2: float, vmin: float = 1e-8):
    """Left: the frequency plan (solid 0-1, dashed 1-2 per transmon; arrows from each drive's carrier to its
    endangered spectators' 1-2 transitions, labelled delta/2pi; dotted: other transitions within the window).
    Right: max_phi P2 of each spectator (columns) under each drive (rows), per family; boxed: endangered.
    An endangered spectator's arrow points to its transition nearest the carrier."""
    levels = frame[frame.layer == "level"]
    names = list(dict.fromkeys(levels.spectator))
    x = {k: i for i, k in enumerate(names)}
    fig = plt.figure(figsize=(11.5, 4.6), layout="constrained")
    grid = fig.add_gridspec(2, 4, width_ratios=[1.5, 1, 1, 0.06])
    ax = fig.add_subplot(grid[:, 0])
    for _, r in levels.iterrows():
        ax.hlines(r.f_GHz, x[r.spectator] - 0.3, x[r.spectator] + 0.3, color="k",
                  ls="-" if r.transition == "01" else "--", lw=1.4)
        ax.text(x[r.spectator] + 0.32, r.f_GHz, f"{r.transition}", va="center", fontsize=7)
    near = frame[frame.layer == "neighbour"]
    for _, r in near.iterrows():
        x0, x1 = x[r.drive], x[r.spectator]
        if r.endangered:
            ax.annotate("", (x1, r.f_GHz), (x0, r.carrier_GHz),
                        arrowprops={"arrowstyle": "->", "color": "#d62728", "lw": 1.2})
            ax.text(0.5 * (x0 + x1), 0.5 * (r.carrier_GHz + r.f_GHz), f"{r.delta_MHz:+.0f} MHz", color="#d62728",
                    fontsize=7, ha="center", va="bottom")
        else:
            ax.plot([x0, x1], [r.carrier_GHz, r.f_GHz], color="0.6", ls=":", lw=0.8)
    for k in names:
        f = levels[(levels.spectator == k) & (levels.transition == "01")].f_GHz
        ax.plot(x[k], f.iloc[0], marker="v", color="#1f77b4", ms=6, ls="none",
                label="drive carrier ($f_{01}$)" if k == names[0] else None)
    ax.set_xticks(range(len(names)), names)
    ax.set_xlim(-0.6, len(names) - 0.3)
    ax.set_ylabel("frequency (GHz)")
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.08), frameon=False, fontsize=7)
    ax.set_title(f"frequency plan ({chr(9660)} carrier; red: endangered, P2 > {endangered_P2:g})", fontsize=8)
    leak = frame[frame.layer == "leakage"]
    norm = LogNorm(vmin=vmin, vmax=1.0)
    image = None
    for k, family in enumerate(FAMILY_LABELS):
        a = fig.add_subplot(grid[k // 2, 1 + k % 2])
        sel = leak[leak.family == family]
        matrix = np.full((len(names), len(names)), np.nan)
        for _, r in sel.iterrows():
            matrix[x[r.drive], x[r.spectator]] = r.max_P2
        a.set_facecolor("0.88")
        image = a.imshow(np.maximum(matrix, vmin), norm=norm, cmap="magma_r")  # colours clipped at vmin, text not
        for _, r in sel[sel.endangered.astype(bool)].iterrows():
            a.add_patch(plt.Rectangle((x[r.spectator] - 0.5, x[r.drive] - 0.5), 1, 1, fill=False, ec="#1f77b4", lw=1.5))
        for (i, j), v in np.ndenumerate(matrix):
            if np.isfinite(v):
                a.text(j, i, f"{np.log10(v):.1f}", ha="center", va="center", fontsize=6,
                       color="w" if v > 1e-3 else "k")
        a.set_xticks(range(len(names)), names, fontsize=7)
        a.set_yticks(range(len(names)), names, fontsize=7)
        a.set_title(FAMILY_LABELS[family], fontsize=8)
        if k % 2 == 0:
            a.set_ylabel("driven transmon")
        if k // 2 == 1:
            a.set_xlabel("spectator transmon")
    fig.colorbar(image, cax=fig.add_subplot(grid[:, 3]), label=r"max$_\phi$ P2 of the spectator (log$_{10}$ in cells)")
    theta = frame.theta.iloc[0]
    fig.suptitle(f"chip collision map, theta = {theta}; grey: the drive itself, or not designed (nobody endangered, "
                 "or the single-spectator Wah-Wah keeps every spectator safe)", fontsize=9)
    return fig
