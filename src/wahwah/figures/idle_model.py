"""Figure ``idle_model``: simulated true idling (F1, F2, F_gate) against the supplement's analytic model."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

COLORS = {"F1": "#1f77b4", "F2": "#d62728", "F_gate": "#2ca02c"}
SYMBOLS = {"F1": "$F_1$", "F2": "$F_2$", "F_gate": r"$F_\mathrm{gate}$"}


def plot(frame: pd.DataFrame):
    fig, ax = plt.subplots(figsize=(4.2, 3.0))
    for q, d in frame.groupby("quantity"):
        ax.plot(d.t_idle_us, d.simulated, "o", ms=2.5, color=COLORS[q], label=f"{SYMBOLS.get(q, q)} simulated")
        ax.plot(d.t_idle_us, d.model, "-", lw=1, color=COLORS[q], label=f"{SYMBOLS.get(q, q)} model")
    r = frame.iloc[0]
    name = {"qa": "$Q_a$", "qb": "$Q_b$"}[r.transmon]
    # T_phi from Table S2's T2Ramsey (the engine's input); Figs. 4 and S5 use the simulated Ramsey fit's T2
    ax.set_title(f"{name} true idling: $T_1$ = {r.T1_us:g} $\\mu$s, $T_\\varphi$ = {r.Tphi_us:.3f} $\\mu$s\n"
                 "($T_\\varphi$ from Table S2's $T_2^\\mathrm{Ramsey}$)", fontsize=8)
    ax.set_xlabel(r"idling time $t_i$ ($\mu$s)")
    ax.set_ylabel("fidelity")
    ax.legend(frameon=False, fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return fig
