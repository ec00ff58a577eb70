"""Figure beyond_rwa (issue 20 §2): what the counter-rotating terms change in each RB pulse, on both transmons,
beside the numerical floor of the comparison. :func:`rwa_frame` is the tidy data."""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.figures.style import fill_key, panel_letter, plt

PANELS = {  # panel -> (quantities whose largest |difference| it shows, y label)
    "leakage": (("P2_from_0", "P2_from_1"), r"$|\Delta P(2)|$ after the pulse (probability)"),
    "infidelity": (("process_infidelity_after_z",), r"$1 - F_\mathrm{pro}$ full vs RWA, after a virtual Z"),
    "phase": (("phase_deg",), r"$|\Delta\varphi|$, virtual Z (deg)"),
}
MARKER = {"qa": "o", "qb": "s"}
COLOR = {"qa": "#1f77b4", "qb": "#d62728"}
FLOOR = 1e-14  # plotted in place of an exact zero (log axes)


def pulse_label(row) -> str:
    """'Q_a DRAG π, 16 ns' of a table row."""
    who = {"qa": "Q_a", "qb": "Q_b"}[row["carrier"]]
    theta = {"pi": "π", "pi/2": "π/2"}[row["theta"]]
    return f"{who} {'DRAG' if row['envelope'] == 'drag' else 'Wah-Wah'} {theta}, {row['tg_ns']:g} ns"


def rwa_frame(table: pd.DataFrame) -> pd.DataFrame:
    """Tidy rows (panel, pulse, label, transmon, value, floor): per pulse and transmon the largest |difference| of the
    panel's quantities and the numerical floor (largest step_change + truncation_change) beside it."""
    pulses = table[table.kind == "pulse"]
    rows = []
    for (pulse, transmon), group in pulses.groupby(["pulse", "transmon"], sort=False):
        first = group.iloc[0]
        for panel, (quantities, _) in PANELS.items():
            sel = group[group.quantity.isin(quantities)]
            rows.append({"panel": panel, "pulse": pulse, "label": pulse_label(first), "transmon": transmon,
                         "value": float(np.max(np.abs(sel.difference))),
                         "floor": float(np.max(sel.step_change + sel.truncation_change))})
    return pd.DataFrame(rows)


def plot_rwa(data: pd.DataFrame):
    """Three panels (leakage, process infidelity, phase) side by side, the pulses down the y axis: filled markers the
    full-minus-RWA change on Q_a (circles) and Q_b (squares), open markers the numerical floor."""
    labels = list(dict.fromkeys(data.label))
    y = {lab: k for k, lab in enumerate(labels)}
    fig, axes = plt.subplots(1, 3, figsize=(10.0, 6.0), sharey=True, constrained_layout=True)
    for ax, (letter, (panel, (_, xlabel))) in zip(axes, zip("abc", PANELS.items())):
        d = data[data.panel == panel]
        for k, shift in (("qa", -0.15), ("qb", 0.15)):
            dk = d[d.transmon == k]
            ys = np.array([y[lab] for lab in dk.label]) + shift
            ax.plot(np.maximum(dk.value, FLOOR), ys, MARKER[k], color=COLOR[k], ms=5,
                    label={"qa": "on Q_a", "qb": "on Q_b"}[k])
            ax.plot(np.maximum(dk.floor, FLOOR), ys, MARKER[k], color=COLOR[k], mfc="white", ms=4)
        ax.set_xscale("log")
        ax.set_xlabel(xlabel, fontsize=8)
        ax.grid(axis="y", color="0.92", lw=0.5)
        panel_letter(ax, letter)
    axes[0].set_yticks(range(len(labels)))
    axes[0].set_yticklabels(labels, fontsize=7)
    axes[0].invert_yaxis()
    handles, _ = axes[0].get_legend_handles_labels()
    handles += fill_key("full − RWA", "numerical floor (step + truncation)")
    fig.legend(handles=handles, loc="outside lower center", ncol=4, frameon=False, fontsize=7)
    return fig
