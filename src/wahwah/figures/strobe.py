"""Figs. 2 and S2: level populations of Q_a and Q_b during four Q_a pulses."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from wahwah.figures.style import COLORS, ENVELOPE_STYLE, panel_letter

PANELS = [("qa", None, r"$Q_a$, DRAG (dashed) and Wah-Wah (solid)"),
          ("qb", "drag", r"$Q_b$ under $Q_a$ DRAG"), ("qb", "wahwah", r"$Q_b$ under $Q_a$ Wah-Wah")]


# the paper's panel letters: Fig. 2 (b)-(d) (schematic (a) omitted); Fig. S2 (a), (b) show Q_b only
LETTERS = {"pi": "bcd", "pi/2": [None, "a", "b"]}


def plot(data: pd.DataFrame, theta: str, phase_step_deg: float):
    """Three panels as in the paper's Fig. 2 (b)-(d) (Fig. S2: Q_a, then (a) and (b)); returns the figure."""
    fig, axes = plt.subplots(3, 1, figsize=(4.8, 6.6), sharex=True)
    for ax, (qubit, envelope, title), letter in zip(axes, PANELS, LETTERS.get(theta, [None] * 3)):
        if letter:
            panel_letter(ax, letter)
        sel = data[data.qubit == qubit]
        for env in ([envelope] if envelope else ["drag", "wahwah"]):
            for level, trace in sel[sel.envelope == env].groupby("level"):
                style = ENVELOPE_STYLE[env]
                ax.plot(trace.t_ns, trace.population, color=COLORS[str(level)], ls=style["ls"],
                        lw=1.2, label=f"$P_{{{level}}}$" if env == (envelope or "wahwah") else None)
        ax.set_ylim(-0.03, 1.03)
        ax.set_ylabel("population")
        ax.set_title(title, fontsize=9)
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
    label = r"\pi" if theta == "pi" else r"\pi/2"
    axes[0].text(0.0, 1.25, rf"four $Q_a$ ${label}$ pulses, phases $\phi, 2\phi, 3\phi, 4\phi$, "
                 rf"$\phi={phase_step_deg:g}^\circ$", transform=axes[0].transAxes, fontsize=9)
    axes[-1].set_xlabel("time $t$ (ns)")
    fig.align_ylabels(axes)
    return fig
