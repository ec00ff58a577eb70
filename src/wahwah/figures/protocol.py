"""Figure ``estimator_distribution``: the paper's RB estimator over repeated virtual experiments (issue 19, §2).

One panel per case (one row per device model: the supplement's, the calibrated posterior mean): histograms of the fitted EPS over fresh-seed repeats of the protocol (the
paper's estimator filled, the other form outlined), the paper's value (solid line), §1's exact
eps (dashed) and the percentile of the paper's value in the paper's estimator's distribution.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import FuncFormatter
import numpy as np
import pandas as pd

from wahwah.analysis.protocol import percentile_of

TITLES = {"qb_alternating_drag": r"$Q_b$, $Q_a$ DRAG", "qb_alternating_wahwah_paper": r"$Q_b$, $Q_a$ Wah-Wah (S3)",
          "qb_alternating_wahwah_optimised": r"$Q_b$, $Q_a$ Wah-Wah (opt.)", "qb_standard": r"$Q_b$ standard",
          "qa_standard": r"$Q_a$ standard"}
COLORS = {"leakage": "#d62728", "standard": "#1f77b4"}
MODEL_NAMES = {"supplement": "supplement's model", "calibrated": "calibrated (posterior mean)"}


def frame(dist: pd.DataFrame, shots: int) -> pd.DataFrame:
    """Tidy rows of the figure: the converged fits of the first Pauli set at ``shots``, every device model."""
    pauli = dist.pauli_set.iloc[0]
    sel = dist[(dist.shots == shots) & (dist.pauli_set == pauli) & dist.converged]
    return sel[["device_model", "case", "pauli_set", "shots", "model", "repeat", "eps", "A", "alpha", "gamma",
                "paper_eps", "paper_estimator", "eps_exact"]].reset_index(drop=True)


def plot(data: pd.DataFrame):
    cases, models = list(dict.fromkeys(data.case)), list(dict.fromkeys(data.device_model))
    fig, axes = plt.subplots(len(models), len(cases), figsize=(2.3 * len(cases) + 0.4, 2.6 * len(models)),
                             squeeze=False)
    for row, device_model in zip(axes, models):
        for ax, case in zip(row, cases):
            d = data[(data.case == case) & (data.device_model == device_model)]
            if d.empty:
                ax.set_axis_off()
                continue
            paper, exact, estimator = d.paper_eps.iloc[0], d.eps_exact.iloc[0], d.paper_estimator.iloc[0]
            lo, hi = min(d.eps.min(), paper, exact), max(d.eps.max(), paper, exact)
            bins = np.linspace(0.9 * lo, 1.1 * hi, 25)
            for model, g in d.groupby("model"):
                own = model == estimator
                ax.hist(g.eps, bins=bins, color=COLORS.get(model, "0.5"), alpha=0.6 if own else 1.0,
                        histtype="stepfilled" if own else "step", lw=1)
            ax.axvline(paper, color="k", lw=1.2)
            ax.axvline(exact, color="k", lw=1, ls="--")
            pct = percentile_of(d[d.model == estimator].eps, paper)
            ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{100 * x:.3g}"))
            where = f"{MODEL_NAMES.get(device_model, device_model)}\n" if len(models) > 1 else ""
            ax.set_title(f"{TITLES.get(case, case)}\n{where}paper at percentile {pct:.0f}", fontsize=7.5)
            ax.set_xlabel("fitted EPS (%)")
        row[0].set_ylabel("repeats")
    handles = [Patch(color=COLORS["leakage"], alpha=0.6, label="leakage form"),
               Patch(color=COLORS["standard"], alpha=0.6, label="standard form"),
               Patch(fill=False, ec="0.3", label="outline: not the paper's\nestimator of the case"),
               Line2D([], [], color="k", lw=1.2, label="paper"), Line2D([], [], color="k", ls="--", label="exact (§1)")]
    axes[0][-1].legend(handles=handles, frameon=False, fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    r = data.iloc[0]
    fig.suptitle(f"The paper's RB protocol repeated: {r.pauli_set} Pauli set, {r.shots} shots", fontsize=8)
    fig.tight_layout()
    return fig
