"""Figure of the model comparison (issue 20 §2): each model's training chi2 and Laplace log-evidence, and its
held-out predictions with their intervals beside the paper's. :func:`comparison_frame` is the tidy data."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.ticker import MaxNLocator

from wahwah.figures.inference_loo import QUANTITY_LABEL
from wahwah.figures.style import plt

COLOR = {"supplement": "0.4", "calibrated": "#d62728"}
OTHER = "#1f77b4"  # every extension


def comparison_frame(table: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows (panel, model, switch, value, low, high, unit, reference, reference_sd) of every panel."""
    rows = []
    ref = table.set_index("model").log_evidence_laplace.get("calibrated", np.nan)
    for r in table.to_dict("records"):
        base = {"model": r["model"], "switch": r["switch"] if isinstance(r["switch"], str) else ""}
        rows.append({**base, "panel": "chi2", "value": r["chi2"], "low": np.nan, "high": np.nan, "unit": "1",
                     "reference": r["n_obs"], "reference_sd": np.nan})
        rows.append({**base, "panel": "log_evidence", "value": r["log_evidence_laplace"] - ref, "low": np.nan,
                     "high": np.nan, "unit": "nats", "reference": 0.0, "reference_sd": np.nan})
        for q in QUANTITY_LABEL:
            rows.append({**base, "panel": q, "value": r[q], "low": r[f"{q}_ci68_low"], "high": r[f"{q}_ci68_high"],
                         "unit": "1", "reference": r[f"{q}_paper"], "reference_sd": r[f"{q}_paper_sd"]})
    return pd.DataFrame(rows)


def plot_comparison(data: pd.DataFrame):
    """3 x 3 panels: training chi2, log-evidence relative to the calibrated model, the seven held-out numbers;
    the models down the y axis."""
    order = list(dict.fromkeys(data.model))
    y = {m: k for k, m in enumerate(order)}
    fig, axes = plt.subplots(3, 3, figsize=(10.0, 7.5), constrained_layout=True)
    handles = {}
    for k, (ax, panel) in enumerate(zip(axes.ravel(), ["chi2", "log_evidence", *QUANTITY_LABEL])):
        d = data[data.panel == panel]
        for r in d.itertuples():
            color = COLOR.get(r.model, OTHER)
            err = [[max(r.value - r.low, 0)], [max(r.high - r.value, 0)]] if np.isfinite(r.low) else None
            h = ax.errorbar(r.value, y[r.model], xerr=err, fmt="o", color=color, ms=4, capsize=2,
                            label="extension" if r.model not in COLOR else f"{r.model} model")
            handles.setdefault(h.get_label(), h)
        if panel == "chi2":
            h = ax.axvline(d.reference.iloc[0], color="k", ls=":", lw=0.8, label="number of observations")
            ax.set_xlabel(r"training $\chi^2$ (number)", fontsize=8)
        elif panel == "log_evidence":
            h = ax.axvline(0.0, color="k", ls=":", lw=0.8, label="calibrated model's evidence")
            ax.set_xlabel(r"$\log Z - \log Z_\mathrm{calibrated}$ (nats, Laplace)", fontsize=8)
        else:
            r = d.iloc[0]
            h = ax.axvspan(r.reference - r.reference_sd, r.reference + r.reference_sd, color="0.85",
                           label="paper $\\pm$ 1 sd") if np.isfinite(r.reference_sd) else None
            ax.set_xlabel(QUANTITY_LABEL[panel], fontsize=8)
        if h is not None:
            handles.setdefault(h.get_label(), h)
        ax.xaxis.set_major_locator(MaxNLocator(4))
        ax.set_yticks(range(len(order)), order if k % 3 == 0 else [""] * len(order), fontsize=7)
        ax.set_ylim(len(order) - 0.5, -0.5)
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=6, frameon=False,
               bbox_to_anchor=(0.5, 1.0))
    return fig
