"""Simultaneous RB of a chip's pair (beyond the paper): EPS of standard, alternating and simultaneous RB.

Top row: EPS with its 95 % interval per transmon, family and protocol (t_s in the labels); bottom
row: the decays (mean fidelity against N) of each protocol, per transmon, for every family.
The figure's tidy frame (:func:`eps_frame`) is results/chip/simultaneous_rb.csv in plotting order.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

PROTOCOLS = {"standard": "#7f7f7f", "alternating": "#1f77b4", "simultaneous": "#d62728"}
FAMILIES = {"drag": ("DRAG", "--"), "wahwah": ("Wah-Wah", "-"), "joint": ("joint optimal", ":")}


def eps_frame(table: pd.DataFrame) -> pd.DataFrame:
    """The EPS table in plotting order (transmon, family, protocol)."""
    order = {c: {v: i for i, v in enumerate(keys)} for c, keys in (("protocol", PROTOCOLS), ("family", FAMILIES))}
    return table.sort_values(["transmon", "family", "protocol"],
                             key=lambda c: c.map(order[c.name]).fillna(len(order[c.name])) if c.name in order else c,
                             ignore_index=True)


def plot_simultaneous_rb(frame: pd.DataFrame, decays: pd.DataFrame):
    transmons = list(dict.fromkeys(frame.transmon))
    families = list(dict.fromkeys(frame.family))
    fig, axes = plt.subplots(2, len(transmons), figsize=(4.4 * len(transmons), 6.2), layout="constrained",
                             squeeze=False)
    width = 0.8 / len(PROTOCOLS)
    for col, k in enumerate(transmons):
        ax = axes[0][col]
        for j, (protocol, color) in enumerate(PROTOCOLS.items()):
            sel = frame[(frame.transmon == k) & (frame.protocol == protocol)].set_index("family").reindex(families)
            x = np.arange(len(families)) + (j - 1) * width
            err = np.array([sel.eps - sel.eps_ci_low, sel.eps_ci_high - sel.eps])
            ts = sel.t_s_ns.dropna()
            label = f"{protocol} ($t_s$ = {ts.iloc[0]:g} ns)" if len(ts) else protocol
            ax.bar(x, 100 * sel.eps, width, color=color, yerr=100 * np.clip(err, 0, None), capsize=2, label=label)
        ax.set_xticks(np.arange(len(families)), [FAMILIES.get(f, (f,))[0] for f in families])
        ax.set_yscale("log")
        ax.set_ylabel("EPS (%)")
        ax.set_title(f"{k} (t$_g$ = {frame.tg_ns.iloc[0]:g} ns)", fontsize=9)
        ax.legend(fontsize=7, frameon=False)
        ax = axes[1][col]
        for protocol, color in PROTOCOLS.items():
            for family in families:
                d = decays[(decays.transmon == k) & (decays.protocol == protocol) & (decays.family == family)]
                ax.errorbar(d.n_pi2, d.fidelity_mean, d.fidelity_sem, color=color, ms=2.5, marker="o", lw=0.9,
                            ls=FAMILIES.get(family, (family, "-"))[1], label=f"{protocol}, {family}")
        ax.set_xlabel(r"number of $\pi/2$ pulses $N$")
        ax.set_ylabel(f"fidelity of {k}")
        ax.legend(fontsize=6, frameon=False, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    return fig
