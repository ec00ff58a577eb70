"""Figures of the tomography stage: ``fig4`` (F_gate), ``figS5`` (F1, F2) and ``qpt_ptm`` (transfer matrices).

Markers: the paper's estimator (unweighted least squares through the simulated readout);
open markers: the CPTP fit; lines: the exact process of the engine; grey: the supplement's
true-idling model with T1 and the simulated Ramsey T_phi.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.figures.style import fill_key, panel_letter

STYLE = {("true_idle", "none"): ("true idling", "#1f77b4", "o"),
         ("drag_rb", None): ("$Q_a$ DRAG RB", "#d62728", "v"),
         ("wahwah_rb", "paper"): ("$Q_a$ Wah-Wah RB (Table S3)", "#2ca02c", "s"),
         ("wahwah_rb", "optimised"): ("$Q_a$ Wah-Wah RB (optimised)", "#9467bd", "D")}


def _style(scenario: str, parameters: str):
    return STYLE.get((scenario, parameters)) or STYLE[(scenario, None)]


QUANTITY_LABELS = {"F_gate": r"$F_\mathrm{gate}$", "F1": "$F_1$", "F2": "$F_2$"}


def plot_fidelities(table: pd.DataFrame, quantities: list[str]):
    """One column per t_g, one row per quantity, against t_i (us); the paper's panel letters.

    Fig. 4: (b)-(d) the three t_g (the pulse-sequence schematic (a) omitted); Fig. S5: (a)-(c) F1 and
    (d)-(f) F2. Bars: the least-squares estimate's 95 % bootstrap interval (``{q}_ci_low``, ``{q}_ci_high``)
    where the table has it. Grey lines at 0 and 1: the physical range, which the unconstrained
    least-squares estimate may leave (SPAM at t_i = 0, noise at long t_i); drawn unclipped.
    """
    tgs = sorted(table.tg_ns.unique())
    fig, axes = plt.subplots(len(quantities), len(tgs), figsize=(3.3 * len(tgs) + 2.4, 2.9 * len(quantities)),
                             squeeze=False, sharex=True)
    letters = "bcd" if quantities == ["F_gate"] else "abcdefghi"
    for j, tg in enumerate(tgs):
        at = table[np.isclose(table.tg_ns, tg)]
        for i, q in enumerate(quantities):
            ax = axes[i, j]
            model = at[(at.scenario == "true_idle") & (at.estimator == "exact")].sort_values("t_idle_ns")
            ax.plot(model.t_idle_ns / 1e3, model[f"{q}_model"], color="0.5", lw=1.2,
                    label="supplement's model (true idling)")
            for (scenario, params), grp in at.groupby(["scenario", "parameters"], sort=False):
                label, color, marker = _style(scenario, params)
                ex = grp[grp.estimator == "exact"].sort_values("t_idle_ns")
                ax.plot(ex.t_idle_ns / 1e3, ex[q], color=color, lw=0.8)
                ls = grp[grp.estimator == "lsq"].sort_values("t_idle_ns")
                yerr = None
                if f"{q}_ci_low" in ls:
                    yerr = np.vstack([ls[q] - ls[f"{q}_ci_low"], ls[f"{q}_ci_high"] - ls[q]]).clip(min=0)
                ax.errorbar(ls.t_idle_ns / 1e3, ls[q], yerr=yerr, ls="none", marker=marker, ms=3.5, color=color,
                            capsize=1.5, lw=0.7, label=label)
                cp = grp[grp.estimator == "cptp"].sort_values("t_idle_ns")
                ax.plot(cp.t_idle_ns / 1e3, cp[q], ls="none", marker=marker, ms=5, mfc="none", color=color, mew=0.6)
            low = ax.get_ylim()[0]
            for bound in (0.0, 1.0):  # the physical range, where the data reach it (no axis stretched to 0)
                if bound > low:
                    ax.axhline(bound, color="0.75", lw=0.6, ls=":", zorder=0)
            ax.set_ylabel(QUANTITY_LABELS[q])
            panel_letter(ax, letters[i * len(tgs) + j])
            ax.set_title(f"$t_g$ = {tg:g} ns", fontsize=8, loc="right")
            if i == len(quantities) - 1:
                ax.set_xlabel(r"idle time $t_i$ ($\mu$s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    keys = [*fill_key("filled: least squares (the paper's estimator)", "open: CPTP fit"),
            plt.Line2D([], [], ls="none", marker="|", ms=8, mew=0.7, color="0.3",
                       label="bars: 95 % bootstrap interval (least squares)"),
            plt.Line2D([], [], color="0.3", lw=0.8, label="lines: exact process (no readout)"),
            plt.Line2D([], [], color="0.75", lw=0.6, ls=":", label="physical range [0, 1]")]
    axes[0, -1].legend(handles + keys, labels + [k.get_label() for k in keys], frameon=False, fontsize=6.5,
                       loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    return fig


def ptm_frame(ptm: pd.DataFrame, t_idle_ns: float) -> pd.DataFrame:
    """The transfer matrices the heat maps show: every scenario's lsq and exact R at ``t_idle_ns`` (shortest t_g)."""
    tg = ptm.tg_ns.min()
    sel = ptm[np.isclose(ptm.tg_ns, tg) & np.isclose(ptm.t_idle_ns, t_idle_ns) & ptm.estimator.isin(["lsq", "exact"])]
    return sel.reset_index(drop=True)


ESTIMATOR_LABELS = {"lsq": "least squares", "exact": "exact process", "cptp": "CPTP fit"}


def plot_ptm(sel: pd.DataFrame):
    """Heat maps of R_pq (9 x 4): columns the scenarios, rows least squares and the exact process."""
    cases = sel.drop_duplicates(["scenario", "parameters"])[["scenario", "parameters"]].values.tolist()
    fig, axes = plt.subplots(2, len(cases), figsize=(1.9 * len(cases) + 1.4, 5.4), squeeze=False, sharex=True,
                             sharey=True, layout="constrained")
    for j, (scenario, params) in enumerate(cases):
        for i, est in enumerate(("lsq", "exact")):
            d = sel[(sel.scenario == scenario) & (sel.parameters == params) & (sel.estimator == est)]
            r = np.zeros((9, 4))
            r[d.p.values - 1, d.q.values - 1] = d.value.values
            ax = axes[i, j]
            im = ax.imshow(r, cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
            ax.set_xticks(range(4), [f"$P^{{(2)}}_{q}$" for q in range(1, 5)], fontsize=6)
            ax.set_yticks(range(9), [f"$P^{{(3)}}_{p}$" for p in range(1, 10)], fontsize=6)
            if i == 0:
                ax.set_title(_style(scenario, params)[0], fontsize=7)
        axes[0, 0].set_ylabel(ESTIMATOR_LABELS["lsq"], fontsize=8)
        axes[1, 0].set_ylabel(ESTIMATOR_LABELS["exact"], fontsize=8)
    fig.colorbar(im, ax=axes, shrink=0.8, label=r"$R_{pq}$")
    fig.suptitle(f"$t_g$ = {sel.tg_ns.iloc[0]:g} ns, $t_i$ = {sel.t_idle_ns.iloc[0] / 1e3:g} $\\mu$s", fontsize=8)
    return fig


VARIANT_LABELS = {"full": "full model", "no_noise": "no noise (coherent errors only)",
                  "exact_virtual_z": "exact virtual-Z compensation", "no_qb_frequency_noise": "no $Q_b$ 1/f noise",
                  "no_qb_white_dephasing": "no $Q_b$ white dephasing", "no_qb_relaxation": "no $Q_b$ relaxation",
                  "qb_level2_flux_dispersion": r"$|2_b\rangle$'s own flux dispersion",
                  "one_over_f_amplitude_low": "$Q_b$ 1/f amplitude: low end of Table S2",
                  "one_over_f_amplitude_high": "$Q_b$ 1/f amplitude: high end of Table S2"}
LEAK_FLOOR = 1e-12  # leakage below this (none, by construction in the noise-free variants) is drawn as a zero bar


def plot_budget(budget: pd.DataFrame):
    """QPT budget at the shortest t_g: per Q_a scenario (columns) the F_gate shortfall to true idling under each
    variant (rows of the top panels, bars per t_i) and the Q_b leakage per Q_a pulse (bottom, log scale).

    The budget is the engine's exact process averaged over the Q_a sequences: it has no sampling interval.
    """
    tg = budget.tg_ns.min()
    at = budget[np.isclose(budget.tg_ns, tg) & (budget.scenario != "true_idle")]
    cases = at.drop_duplicates(["scenario", "parameters"])[["scenario", "parameters"]].values.tolist()
    variants = list(dict.fromkeys(at.variant))
    times = sorted(at.t_idle_us.unique())
    height = 0.25 * len(variants) * max(1, len(times) / 3) + 0.8
    fig, axes = plt.subplots(2, len(cases), figsize=(2.6 * len(cases) + 2.6, 2 * height + 1.0), squeeze=False,
                             sharey=True)
    y = np.arange(len(variants))
    width = 0.8 / len(times)
    shades = plt.cm.viridis(np.linspace(0.15, 0.85, len(times)))
    leaks = at.P_leak_per_qa_pulse.fillna(0).to_numpy()
    any_none = bool((leaks < LEAK_FLOOR).any())
    leak_lo = LEAK_FLOOR / 3 if any_none else leaks.min() / 10
    for j, (scenario, params) in enumerate(cases):
        grp = at[(at.scenario == scenario) & (at.parameters == params)]
        for k, t in enumerate(times):
            sel = grp[np.isclose(grp.t_idle_us, t)].set_index("variant").reindex(variants)
            off = (k - (len(times) - 1) / 2) * width
            axes[0, j].barh(y + off, 100 * sel.shortfall, height=width, color=shades[k],
                            label=f"$t_i$ = {t:g} $\\mu$s")
            leak = sel.P_leak_per_qa_pulse
            none = leak.fillna(0) < LEAK_FLOOR  # a dot plot: a bar on a log axis has no meaningful base
            axes[1, j].plot(leak.where(~none), y + off, ls="none", marker="o", ms=3.5, color=shades[k])
            axes[1, j].plot(np.full(int(none.sum()), LEAK_FLOOR), (y + off)[none.to_numpy()], ls="none", marker="<",
                            ms=4, mfc="none", color=shades[k])
        axes[0, j].axvline(0, color="0.3", lw=0.6)
        axes[0, j].set_title(_style(scenario, params)[0], fontsize=8)
        axes[0, j].set_xlabel(r"$F_\mathrm{gate}$ shortfall to true idling (%)", fontsize=7)
        axes[1, j].set_xscale("log")
        axes[1, j].set_xlim(leak_lo, 3 * max(at.P_leak_per_qa_pulse.max(), 10 * LEAK_FLOOR))
        axes[1, j].grid(axis="y", color="0.92", lw=0.5)
        axes[1, j].xaxis.set_major_locator(plt.matplotlib.ticker.LogLocator(numticks=4))
        axes[1, j].set_xlabel(r"$Q_b$ leakage $P_\mathrm{leak}$ per $Q_a$ pulse", fontsize=7)
    for i in range(2):
        axes[i, 0].set_yticks(y, [VARIANT_LABELS.get(v, v.replace("_", " ")) for v in variants], fontsize=6.5)
    axes[0, 0].invert_yaxis()
    for k, ax in enumerate(axes.ravel()):
        panel_letter(ax, "abcdefghij"[k])
    floor = rf"$10^{{{np.log10(LEAK_FLOOR):.0f}}}$"
    keys = [plt.Line2D([], [], ls="none", marker="o", ms=3.5, color="0.3", label="dots: leakage per $Q_a$ pulse"),
            plt.Line2D([], [], ls="none", marker="<", ms=4, mfc="none", color="0.3", label=f"none (below {floor})")
            ][:2 if any_none else 1]
    axes[0, -1].legend(frameon=False, fontsize=6.5, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    axes[1, -1].legend(handles=keys, frameon=False, fontsize=6.5, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle(f"$t_g$ = {tg:g} ns, exact process (no readout) averaged over the $Q_a$ sequences: no sampling "
                 "interval", fontsize=8)
    fig.tight_layout()
    return fig
