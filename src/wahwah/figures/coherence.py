"""Figure ``coherence``: simulated Ramsey and echo signals of Q_a and Q_b with their fits."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

NAMES = {"qa": "$Q_a$", "qb": "$Q_b$"}


def plot(traces: pd.DataFrame, t2: pd.DataFrame):
    """2 x 2 panels: rows transmons, columns Ramsey / echo; fitted T2 against Table S2."""
    fig, axes = plt.subplots(2, 2, figsize=(7.0, 4.8), sharey=True)
    for i, (k, res) in enumerate(t2.set_index("transmon").iterrows()):
        for j, (exp, title) in enumerate((("ramsey", "Ramsey"), ("echo", "echo"))):
            ax = axes[i, j]
            d = traces[(traces.transmon == k) & (traces.experiment == exp)]
            ax.plot(d.tau_us, d.signal, "o", ms=2.5, color="#1f77b4", label="simulated")
            ax.plot(d.tau_us, d.fit, "-", lw=1, color="#d62728", label="fit")
            ax.plot(d.tau_us, d.envelope, "--", lw=0.8, color="0.4", label="fitted envelope")
            key = f"T2_{exp}_us"
            ax.set_title(f"{NAMES[k]} {title}: $T_2$ = {res[key]:.3f} $\\mu$s (Table S2: {res[key.replace('_us', '_table_us')]:.2f})",
                         fontsize=8)
            ax.set_xlabel(r"free time $\tau$ ($\mu$s)")
            if j == 0:
                ax.set_ylabel(r"$P_1(\phi) - P_1(\phi+\pi)$")
    axes[0, 0].legend(frameon=False, fontsize=7)
    fig.tight_layout()
    return fig
