"""Figure ``virtual_z``: induced spectator phase against the number of driven pulses, and the coupling scan."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from wahwah.experiments.virtualz import PAPER_DEG
from wahwah.figures.style import typeset

LABELS = {("qb", "qa"): r"$Q_b$ under $Q_a$", ("qa", "qb"): r"$Q_a$ under $Q_b$"}
MARKERS = {"x": "o", "y": "x"}
THETA = {"pi": r"$\pi$", "pi/2": r"$\pi/2$", "pi2": r"$\pi/2$"}


def plot(traces: pd.DataFrame, table: pd.DataFrame, scan: pd.DataFrame, coupling: dict):
    """Phase vs n for each pair, one line per pulse type and axis; Q_a phase per pi vs lambda_1."""
    fig, axes = plt.subplots(1, 3, figsize=(9.5, 4.2))
    for ax, (pair, label) in zip(axes[:2], LABELS.items()):
        sel = traces[(traces.spectator == pair[0]) & (traces.driven == pair[1])]
        for (env, th, params), grp in sel.groupby(["envelope", "theta", "parameters"]):
            row = table[(table.spectator == pair[0]) & (table.envelope == env) & (table.theta == th)
                        & (table.parameters == params)].iloc[0]
            paper = "" if pd.isna(row.paper_deg_per_pulse) else f", paper {row.paper_deg_per_pulse:g}"
            line = None
            for axis, d in grp.groupby("axis"):
                line = ax.plot(d.n, d.phase_deg, marker=MARKERS[axis], ls="-" if axis == "x" else ":", ms=4,
                               color=line[0].get_color() if line else None,
                               label=f"{typeset(env)} {THETA[th]} ({typeset(params)}): "
                               f"{row.phase_deg_per_pulse:.1f}$^\\circ$/pulse{paper}" if axis == "x" else None)
        ax.set_title(label + " pulses", fontsize=8)
        ax.set_xlabel("number of driven pulses $n$")
        ax.set_ylabel("induced phase (deg)")
        handles, labels = ax.get_legend_handles_labels()
        keys = [plt.Line2D([], [], color="0.3", marker="o", ms=4, label="pulses about $x$"),
                plt.Line2D([], [], color="0.3", marker="x", ls=":", ms=4, label="pulses about $y$")]
        ax.legend(handles + keys, labels + [k.get_label() for k in keys], frameon=False, fontsize=6,
                  loc="upper center", bbox_to_anchor=(0.5, -0.25))
    ax = axes[2]
    ax.plot(scan.lambda1_qb_drive_on_qa, scan.qa_phase_deg_per_pulse, "o-", ms=3)
    paper = PAPER_DEG[("qa", "qb", "drag", "pi")]
    ax.axhline(paper, color="0.5", ls="--", lw=0.8, label=f"paper {paper:g}$^\\circ$")
    ax.axvline(coupling["derived"], color="#2ca02c", lw=0.8, label=f"derived $\\lambda_1$ = {coupling['derived']:.2f}")
    ax.axvline(coupling["used"], color="#d62728", lw=0.8, ls=":",
               label=f"used ({coupling.get('choice', '')}) $\\lambda_1$ = {coupling['used']:.3f}")
    ax.set_xlabel(r"$\lambda_1$ of the $\omega_{01}^b$ drive on $Q_a$ (dimensionless)")
    ax.set_ylabel(r"$Q_a$ phase per $Q_b$ DRAG $\pi$ (deg)")
    ax.legend(frameon=False, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.25))
    fig.tight_layout()
    return fig
