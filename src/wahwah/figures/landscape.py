"""Fig. S3 (max_phi P2b against the Wah-Wah modulation) and the DRAG / Wah-Wah speed limit."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm

from wahwah.figures.style import panel_letter

THETA_LABELS = {"pi": r"$\pi$", "pi/2": r"$\pi/2$"}
FIGS3_COLUMNS = ["bias_point", "tg_ns", "theta", "Am", "fm_MHz", "max_P2b", "gate_error", "internal_leakage",
                 "valid"]
BIAS_COLORS = {1: "#1f77b4", 2: "#d62728", 3: "#2ca02c"}


def panel_frame(keys: dict, arrays: dict) -> pd.DataFrame:
    """Tidy rows (FIGS3_COLUMNS) of one landscape panel's arrays."""
    am, fm = np.meshgrid(arrays["Am"], arrays["fm_MHz"], indexing="ij")
    frame = pd.DataFrame({"Am": am.ravel(), "fm_MHz": fm.ravel(), **{
        k: arrays[k].ravel() for k in ("max_P2b", "gate_error", "internal_leakage", "valid")}})
    for key, value in reversed(list(keys.items())):
        frame.insert(0, key, value)
    return frame[FIGS3_COLUMNS]


def plot_figS3(data: pd.DataFrame, optima: pd.DataFrame, vmin: float = 1e-6, delta_MHz: float | None = None,
               letters: tuple[str, str] | None = None):
    """Image plots of max_phi P2b for pi and pi/2 (columns) of one (bias point, t_g).

    Invalid points are grey; circles mark Table S3's manual optima (where the table has one), stars
    the simulated ones: the lowest max_phi P2b among the points whose gate error is below the cap
    (white dashed contour; the region beyond it hatched). ``letters``: the paper's panel letters
    (Fig. S3's simulated panels are (b) and (d)). Legend below the panels.
    """
    fig, axes = plt.subplots(1, 2, figsize=(7.4, 3.6), sharey=True, constrained_layout=True)
    norm = LogNorm(vmin=vmin, vmax=1.0)
    image = None
    for k, (ax, theta) in enumerate(zip(axes, THETA_LABELS)):
        sel = data[data.theta == theta]
        am, fm = np.sort(sel.Am.unique()), np.sort(sel.fm_MHz.unique())
        values = sel.pivot(index="fm_MHz", columns="Am", values="max_P2b").loc[fm, am].to_numpy()
        cmap = plt.get_cmap("viridis").copy()
        cmap.set_bad("0.75")
        image = ax.pcolormesh(am, fm, np.ma.masked_invalid(np.clip(values, vmin, None)), norm=norm, cmap=cmap,
                              shading="nearest")
        opt = optima[optima.theta == theta]
        if len(opt) and np.isfinite(opt.gate_error_cap.iloc[0]):
            cap = opt.gate_error_cap.iloc[0]
            error = sel.pivot(index="fm_MHz", columns="Am", values="gate_error").loc[fm, am].to_numpy()
            if np.nanmin(error) < cap < np.nanmax(error):
                ax.contour(am, fm, error, levels=[cap], colors="w", linewidths=0.9, linestyles="--")
                ax.contourf(am, fm, np.where(np.isfinite(error), error, 0.0), levels=[cap, np.inf], colors="none",
                            hatches=["////"])
            ax.text(0.02, 0.02, f"gate-error cap {cap:.2g}", transform=ax.transAxes, fontsize=6.5, color="w",
                    va="bottom", ha="left")
        paper = opt[np.isfinite(opt.Am_paper)]
        if len(paper):
            ax.plot(paper.Am_paper, paper.fm_MHz_paper, "o", mfc="none", mec="w", mew=1.5, ms=8,
                    label="Table S3 (manual optimum)")
        ax.plot(opt.Am_opt, opt.fm_MHz_opt, "*", color="#ff7f0e", mec="k", mew=0.5, ms=11,
                label="simulated optimum (gate error below the cap)")
        ax.set_xlabel(r"$A_m$")
        ax.set_title(f"{THETA_LABELS[theta]} pulses", fontsize=9)
        if letters:
            panel_letter(ax, letters[k])
    axes[0].set_ylabel(r"$\omega_m/2\pi$ (MHz)")
    entries = {}
    for ax in axes:
        for h, label in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(label, h)
    if "Table S3 (manual optimum)" in entries:  # its white ring, drawn dark on the white legend
        entries["Table S3 (manual optimum)"] = plt.Line2D([], [], ls="none", marker="o", mfc="none", mec="0.2",
                                                          mew=1.5, ms=8)
    entries["gate error = cap (hatched: above it)"] = plt.Line2D([], [], color="0.3", ls="--", lw=0.9)
    fig.legend(list(entries.values()), list(entries), loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    fig.colorbar(image, ax=axes, label=r"$\max_\phi P_2^b$")
    keys = data.iloc[0]
    delta = "" if delta_MHz is None else f", $\\delta/2\\pi$ = {delta_MHz:.0f} MHz"
    fig.suptitle(f"bias point {keys.bias_point}{delta}, $t_g$ = {keys.tg_ns:g} ns", fontsize=9)
    return fig


def speed_limit_frame(optima: pd.DataFrame, deltas_MHz: dict[int, float]) -> pd.DataFrame:
    """Tidy rows: bias_point, tg_ns, theta, envelope (drag / wahwah), max_P2b, gate_error, tg_delta."""
    rows = []
    for _, r in optima.iterrows():
        for env, p2b, err in (("drag", r.max_P2b_drag, r.gate_error_drag), ("wahwah", r.max_P2b_opt, r.gate_error_opt)):
            rows.append({"bias_point": r.bias_point, "tg_ns": r.tg_ns, "theta": r.theta, "envelope": env,
                         "max_P2b": p2b, "gate_error": err,
                         "tg_delta": r.tg_ns * abs(deltas_MHz[int(r.bias_point)]) * 1e-3})
    return pd.DataFrame(rows).sort_values(["theta", "bias_point", "envelope", "tg_ns"], ignore_index=True)


def plot_speed_limit(data: pd.DataFrame, deltas_MHz: dict[int, float], floor: float = 1e-7):
    """max_phi P2b against t_g: DRAG (dashed) and the optimised Wah-Wah (solid), per bias point.

    Dotted verticals: the speed limit 2 pi / |delta| of each bias point. Wah-Wah values below
    ``floor`` are exact cancellations to the optimiser's resolution (they scatter from 1e-8 to
    1e-13 between neighbouring t_g, a floor and no trend): drawn as open triangles on the floor (offset per bias point),
    with no line through them, the band below the floor shaded.
    """
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.6), sharey=True, layout="constrained")
    for ax, theta in zip(axes, THETA_LABELS):
        sel = data[data.theta == theta]
        for bias, group in sel.groupby("bias_point"):
            color = BIAS_COLORS.get(int(bias), "k")
            for env, ls in (("drag", "--"), ("wahwah", "-")):
                g = group[group.envelope == env]
                above = g.max_P2b >= floor
                ax.semilogy(g.tg_ns, g.max_P2b.where(above), ls, marker="o", ms=3, color=color,
                            label=f"bias {bias}, {'DRAG' if env == 'drag' else 'Wah-Wah'}")
                below = g[~above]
                if len(below):
                    ax.semilogy(below.tg_ns + 0.3 * (int(bias) - 2), np.full(len(below), floor), ls="none", marker="v", ms=4, mfc="none",
                                color=color)
            ax.axvline(1e3 / abs(deltas_MHz[int(bias)]), color=color, ls=":", lw=1)
        ax.axhspan(floor / 30, floor, color="0.92", zorder=0)
        ax.set_xlabel(r"$t_g$ (ns)")
        ax.set_title(f"{THETA_LABELS[theta]} pulses", fontsize=9)
    axes[0].set_ylabel(r"$\max_\phi P_2^b$ after four $Q_a$ pulses")
    axes[0].set_ylim(floor / 30, 3.0)
    handles, labels = axes[0].get_legend_handles_labels()
    handles += [plt.Line2D([], [], ls="none", marker="v", ms=4, mfc="none", color="0.3"),
                plt.Line2D([], [], color="0.3", ls=":", lw=1)]
    labels += [f"Wah-Wah below $10^{{{np.log10(floor):.0f}}}$: the optimiser's floor (shaded)", r"speed limit $2\pi/|\delta|$"]
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=7, frameon=False,
               handlelength=3.5)
    return fig
