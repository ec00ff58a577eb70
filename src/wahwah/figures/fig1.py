"""Fig. 1: level diagram of both transmons (a) and DRAG (b) / Wah-Wah (c) pi/2 envelopes."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.physics.pulses import MHZ_PER_RAD_NS, Shape
from wahwah.figures.style import COLORS, QUADRATURE_COLORS


def envelope_table(gates: dict[str, tuple[Shape, float]], n_points: int = 401) -> pd.DataFrame:
    """Tidy (envelope, t_ns, quadrature, omega_MHz) of each gate's Omega_I, Omega_Q / 2pi."""
    rows = []
    for envelope, (shape, amplitude) in gates.items():
        t = np.linspace(0.0, shape.tg_ns, n_points)
        omega_i, omega_q = shape.unit_envelopes(t)
        for quad, values in (("I", omega_i), ("Q", omega_q)):
            rows.append(pd.DataFrame({"panel": "b" if envelope == "drag" else "c", "envelope": envelope,
                                      "t_ns": t, "quadrature": quad,
                                      "omega_MHz": amplitude * values * MHZ_PER_RAD_NS}))
    return pd.concat(rows, ignore_index=True)


def level_table(summary: dict) -> pd.DataFrame:
    """Tidy (transmon, level, frequency_GHz) of the level energies of the device summary."""
    rows = [{"panel": "a", "transmon": name, "level": level, "frequency_GHz": f}
            for name, t in summary["transmons"].items()
            for level, f in enumerate(t["level_frequencies_GHz"][:3])]
    return pd.DataFrame(rows)


def _levels(ax, summary: dict) -> None:
    qa, qb = summary["transmons"]["qa"], summary["transmons"]["qb"]
    for x, (name, t) in zip((0.0, 1.0), (("a", qa), ("b", qb))):
        f = t["level_frequencies_GHz"][:3]
        for level, e in enumerate(f):
            ax.plot([x - 0.3, x + 0.3], [e, e], color=COLORS[str(level)], lw=2)
            ax.text(x + 0.33, e, rf"$|{level}_{name}\rangle$", va="center", fontsize=8)
        for lo, label in ((0, rf"$\omega_{{01}}^{name}/2\pi$ = {f[1]:.3f} GHz"),
                          (1, rf"$\omega_{{12}}^{name}/2\pi$ = {f[2] - f[1]:.3f} GHz")):
            ax.annotate("", xy=(x - 0.1 + 0.2 * lo, f[lo + 1]), xytext=(x - 0.1 + 0.2 * lo, f[lo]),
                        arrowprops={"arrowstyle": "<->", "color": "0.3", "lw": 0.8})
            ax.text(x, (f[lo] + f[lo + 1]) / 2, label, ha="center", va="center", fontsize=6.5,
                    bbox={"fc": "white", "ec": "none", "pad": 0.5})
    ax.set_title(rf"(a) $\delta = \omega_{{12}}^b - \omega_{{01}}^a = 2\pi\times{summary['delta_MHz']:.0f}$ MHz",
                 fontsize=9)
    ax.set_xlim(-0.5, 1.6)
    ax.set_xticks([0, 1], [r"$Q_a$", r"$Q_b$"])
    ax.set_ylabel("level energy / h (GHz)")


def _transitions(ax, summary: dict) -> None:
    """The four transition frequencies on one axis, delta between omega_01^a and omega_12^b."""
    qa, qb = summary["transmons"]["qa"], summary["transmons"]["qb"]
    lines = [(qa["f01_GHz"], r"$\omega_{01}^a$", COLORS["1"], "-"), (qa["f12_GHz"], r"$\omega_{12}^a$", COLORS["2"], "-"),
             (qb["f01_GHz"], r"$\omega_{01}^b$", COLORS["1"], "--"), (qb["f12_GHz"], r"$\omega_{12}^b$", COLORS["2"], "--")]
    freqs = [f for f, *_ in lines]
    span = max(freqs) - min(freqs)
    for f, label, color, ls in lines:
        ax.axvline(f, color=color, lw=1.5, ls=ls)
        # close neighbours (delta apart): each label leans away from the other line
        near = [g for g in freqs if g != f and abs(g - f) < 0.12 * span]
        ha = "center" if not near else ("right" if near[0] > f else "left")
        ax.text(f, 1.04, label, ha=ha, va="bottom", fontsize=7, transform=ax.get_xaxis_transform())
    ax.annotate("", xy=(qb["f12_GHz"], 0.45), xytext=(qa["f01_GHz"], 0.45), xycoords=ax.get_xaxis_transform(),
                arrowprops={"arrowstyle": "<->", "lw": 0.8, "shrinkA": 0, "shrinkB": 0})
    ax.text((qa["f01_GHz"] + qb["f12_GHz"]) / 2, 0.1, r"$\delta$", ha="center", fontsize=8,
            transform=ax.get_xaxis_transform())
    ax.set_yticks([])
    ax.set_xlabel("transition frequency $\\omega/2\\pi$ (GHz)", fontsize=7)
    ax.legend(handles=[plt.Line2D([], [], color="0.3", lw=1.5, label="$Q_a$"),
                       plt.Line2D([], [], color="0.3", lw=1.5, ls="--", label="$Q_b$")],
              loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, fontsize=7)


def plot(summary: dict, envelopes: pd.DataFrame):
    """Fig. 1: (a) levels and transitions, (b) DRAG and (c) Wah-Wah envelopes; returns the figure."""
    fig = plt.figure(figsize=(9.0, 3.6), layout="constrained")
    grid = fig.add_gridspec(2, 3, width_ratios=[1.2, 1, 1], height_ratios=[4, 1])
    _levels(fig.add_subplot(grid[0, 0]), summary)
    _transitions(fig.add_subplot(grid[1, 0]), summary)
    axes = [None, fig.add_subplot(grid[:, 1]), fig.add_subplot(grid[:, 2])]
    for ax, (panel, title) in zip(axes[1:], (("b", "(b) DRAG"), ("c", "(c) Wah-Wah"))):
        sel = envelopes[envelopes.panel == panel]
        for quad, trace in sel.groupby("quadrature"):
            ax.plot(trace.t_ns, trace.omega_MHz, color=QUADRATURE_COLORS[quad], lw=1.4,
                    label=rf"$\Omega_{quad}/2\pi$")
        ax.axhline(0, color="0.6", lw=0.5)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("time $t$ (ns)")
        ax.legend(frameon=False)
    axes[1].set_ylabel("envelope (MHz)")
    return fig
