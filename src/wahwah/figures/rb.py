"""Figures of the RB stage: ``fig3`` (t_g = 16 ns), ``figS4`` (20 and 24 ns) and ``rb_decays``.

EPS against t_s with 95 % bootstrap intervals (the fit model each point's ``selected``
says; a ring marks a leakage-form point in a series that switches form), the linear fits
over the first points of standard RB with their t_s = 0 intercepts, and the fidelity
decays with the converged fits. Filled markers: the Pauli set the experiment used; open
markers: the corrected set.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from wahwah.analysis.rb import MODELS
from wahwah.analysis.rb_tables import select_case
from wahwah.figures.style import fill_key, panel_letter, typeset

NAMES = {"qa": r"$Q_a$", "qb": r"$Q_b$"}
ENVELOPES = {"drag": "DRAG", "wahwah": "Wah-Wah"}
# (target, mode, target envelope/parameters, other envelope/parameters) -> label, colour, marker
SERIES = {
    "qb": [(("standard", "drag", "none", "none"), "no $Q_a$ pulses", "#1f77b4", "o"),
           (("alternating", "drag", "drag", None), "alternating, $Q_a$ DRAG", "#d62728", "v"),
           (("alternating", "drag", "wahwah", "paper"), "alternating, $Q_a$ Wah-Wah (Table S3)", "#2ca02c", "s"),
           (("alternating", "drag", "wahwah", "optimised"), "alternating, $Q_a$ Wah-Wah (optimised)", "#9467bd", "D")],
    "qa": [(("standard", "drag", "none", "none"), "DRAG", "#1f77b4", "o"),
           (("standard", "wahwah:paper", "none", "none"), "Wah-Wah (Table S3)", "#2ca02c", "s"),
           (("standard", "wahwah:optimised", "none", "none"), "Wah-Wah (optimised)", "#9467bd", "D"),
           (("alternating", "drag", "drag", None), "DRAG, alternating with $Q_b$ DRAG", "#ff7f0e", "v"),
           (("alternating", "wahwah:optimised", "drag", None), "Wah-Wah (opt.), alternating", "#8c564b", "^")],
}


def _select(eps: pd.DataFrame, target: str, spec: tuple) -> pd.DataFrame:
    """Rows of one plotted series: spec = (mode, envelope[:parameters], other envelope, other parameters)."""
    mode, env, other, other_params = spec
    env, _, params = env.partition(":")
    return select_case(eps, target, mode, env, other, params or None, other_params)


def series_frame(eps: pd.DataFrame, tg_ns: float) -> pd.DataFrame:
    """The selected-model EPS of every plotted series at ``tg_ns`` (tidy, with its label)."""
    rows = []
    for target, specs in SERIES.items():
        for spec, label, _, _ in specs:
            sel = _select(eps[eps.selected & np.isclose(eps.tg_ns, tg_ns)], target, spec)
            rows.append(sel.assign(series=label))
    return pd.concat(rows, ignore_index=True)


PAULI_LABELS = {"experiment": "filled: the experiment's Pauli set", "corrected": "open: the corrected Pauli set"}
LEAKAGE_RING = {"ls": "none", "marker": "o", "ms": 8, "mfc": "none", "mec": "k", "mew": 0.6}


def intercept_text(intercept: float, low: float, high: float) -> str:
    """The paper's form of the t_s = 0 intercept: "(-6 ± 9)×10⁻⁴" (half the 95 % interval as ±)."""
    return f"$({1e4 * intercept:.0f} \\pm {1e4 * (high - low) / 2:.0f})\\times 10^{{-4}}$"


def _panel(ax, eps: pd.DataFrame, extrapolation: pd.DataFrame, target: str, tg_ns: float, sets: list[str]):
    """EPS (linear axis, as the paper's Figs. 3 and S4) against t_s; the linear fit of standard RB drawn from
    t_s = 0, its intercept marked there with its 95 % interval and quoted as the paper quotes it."""
    quotes, ringed = [], False
    for spec, label, color, marker in SERIES[target]:
        for k, pauli in enumerate(sets):
            sel = _select(eps[eps.selected & np.isclose(eps.tg_ns, tg_ns) & (eps.pauli_set == pauli)], target, spec)
            if sel.empty:
                continue
            err = np.vstack([sel.eps - sel.eps_ci_low, sel.eps_ci_high - sel.eps]).clip(min=0)
            ax.errorbar(sel.ts_ns + 0.8 * k, 100 * sel.eps, yerr=100 * err, ls="none", marker=marker, ms=3.5,
                        color=color, mfc=color if k == 0 else "white", capsize=1.5, lw=0.8,
                        label=label if k == 0 else None)
            leak = sel[sel.model.str.startswith("leakage")]
            if len(leak) and len(leak) < len(sel):  # the series switches fit model: ring the leakage-form points
                ax.plot(leak.ts_ns + 0.8 * k, 100 * leak.eps, **LEAKAGE_RING)
                ringed = True
            if spec[0] == "standard" and k == 0:
                fit = _select(extrapolation[np.isclose(extrapolation.tg_ns, tg_ns)
                                            & (extrapolation.pauli_set == pauli)], target, spec)
                if not fit.empty:
                    r = fit.iloc[0]
                    t = np.linspace(0, sel.ts_ns.max(), 50)
                    ax.plot(t, 100 * (r.intercept + r.slope_per_ns * t), color=color, lw=0.8, ls="--")
                    ax.errorbar([0], [100 * r.intercept], yerr=[[100 * (r.intercept - r.intercept_ci_low)],
                                                                [100 * (r.intercept_ci_high - r.intercept)]],
                                marker="*", ms=7, color=color, capsize=2, lw=0.8, clip_on=False, zorder=5)
                    quotes.append((label, intercept_text(r.intercept, r.intercept_ci_low, r.intercept_ci_high), color))
    for n, (label, text, color) in enumerate(quotes):  # the paper's quote of the intercepts, top left
        ax.text(0.03, 0.97 - 0.075 * n, f"{label}: {text}", transform=ax.transAxes, ha="left", va="top",
                fontsize=6.5, color=color)
    if quotes:
        ax.text(0.03, 1.0, "extrapolated to $t_s = 0$:", transform=ax.transAxes, ha="left", va="bottom", fontsize=6.5)
    ax.axhline(0, color="0.6", lw=0.5)
    ax.set_xlabel(r"step time $t_s$ (ns)")
    ax.set_ylabel(f"{NAMES[target]} error per step (%)")
    return ringed


def plot_eps(eps: pd.DataFrame, extrapolation: pd.DataFrame, gate_times: list[float], sets: list[str]):
    """One column per gate time: Q_b (top) and Q_a (bottom) EPS against t_s, the paper's panel letters.

    Fig. 3 (one gate time): (b) Q_b, (c) Q_a, the schematic (a) omitted; Fig. S4: (a, b) Q_b and (c, d) Q_a.
    Legends right of the last column: the series of each row, the Pauli sets' fills, the fit keys.
    """
    fig, axes = plt.subplots(2, len(gate_times), figsize=(3.6 * len(gate_times) + 2.6, 6.0), squeeze=False,
                             sharex=True)
    ringed = False
    for j, tg in enumerate(gate_times):
        for i, target in enumerate(("qb", "qa")):
            ax = axes[i, j]
            ringed |= _panel(ax, eps, extrapolation, target, tg, sets)
            panel_letter(ax, "bc"[i] if len(gate_times) == 1 else "abcd"[2 * i + j])
            ax.set_title(f"{NAMES[target]}, $t_g$ = {tg:g} ns", fontsize=8, loc="right")
            if i == 0:
                ax.set_xlabel("")
    ts_max = eps[eps.tg_ns.isin(gate_times)].ts_ns.max()
    axes[0, 0].set_xlim(-4, 1.04 * ts_max)
    keys = [*(fill_key(*(PAULI_LABELS.get(s, s) for s in sets[:2])) if len(sets) > 1 else []),
            plt.Line2D([], [], color="0.3", ls="--", lw=0.8, label="linear fit of standard RB, first points"),
            plt.Line2D([], [], color="0.3", ls="none", marker="*", ms=7, label="its $t_s = 0$ intercept (95 %)"),
            *([plt.Line2D([], [], label="fitted by the leakage form\n(other points: paper's form)", **LEAKAGE_RING)]
              if ringed else [])]
    for i in range(2):
        handles, labels = axes[i, -1].get_legend_handles_labels()
        extra = keys if i == 0 else []
        axes[i, -1].legend(handles + extra, labels + [h.get_label() for h in extra], frameon=False, fontsize=6.5,
                           loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    return fig


DECAY_CASES = [("qb", ("standard", "drag", "none", "none")), ("qb", ("alternating", "drag", "drag", None)),
               ("qb", ("alternating", "drag", "wahwah", "optimised"))]


def decay_frame(decays: pd.DataFrame, tg_ns: float, pauli_set: str) -> pd.DataFrame:
    """The decays ``rb_decays`` shows: the shortest t_s of each case at ``tg_ns``."""
    rows = []
    base = decays[np.isclose(decays.tg_ns, tg_ns) & (decays.pauli_set == pauli_set)]
    for target, spec in DECAY_CASES:
        sel = _select(base, target, spec)
        rows.append(sel[np.isclose(sel.ts_ns, sel.ts_ns.min())])
    return pd.concat(rows, ignore_index=True)


MIN_AMPLITUDE = 1e-2  # a decay amplitude B or C below 1 % of the signal is not resolved by the data
A_TOL = 1e-3  # an asymptote this close to a bound of its model is pinned there


def fit_failed(r: pd.Series) -> bool:
    """Whether an RB fit (a row of the EPS table) failed: non-finite, A pinned at a bound, or an unresolved
    decay amplitude (see :data:`MIN_AMPLITUDE`, :data:`A_TOL`)."""
    model = MODELS[r.model]
    if not np.isfinite([r.eps, r.A]).all():
        return True
    lo, hi = model.lower[model.params.index("A")], model.upper[model.params.index("A")]
    if not lo + A_TOL < r.A < hi - A_TOL:
        return True
    return any(p in ("B", "C") and not r[p] > MIN_AMPLITUDE for p in model.params)


def plot_decays(decays: pd.DataFrame, eps: pd.DataFrame):
    """F-bar(N) with the converged fits (failed ones counted in the title, see :func:`fit_failed`); A = 1/3 marked."""
    fig, axes = plt.subplots(1, len(DECAY_CASES), figsize=(11, 3.9), sharey=True)
    styles = {"standard": ("--", "#1f77b4"), "leakage": ("-.", "#d62728"),
              "standard_spam": (":", "#2ca02c"), "leakage_spam": (":", "#9467bd")}
    for ax, (target, spec) in zip(axes, DECAY_CASES):
        d = _select(decays, target, spec)
        ax.errorbar(d.n_pi2, d.fidelity_mean, yerr=d.fidelity_sem, ls="none", marker="o", ms=2.5, color="k", lw=0.6,
                    label="simulated mean (± s.e.m.)")
        fits = eps[(eps.target == target) & (eps["mode"] == spec[0]) & (eps.other_envelope == spec[2])
                   & np.isclose(eps.ts_ns, d.ts_ns.iloc[0]) & np.isclose(eps.tg_ns, d.tg_ns.iloc[0])
                   & (eps.pauli_set == d.pauli_set.iloc[0])]
        if spec[3]:
            fits = fits[fits.other_parameters == spec[3]]
        n = np.linspace(0, d.n_pi2.max(), 200)
        failed = [typeset(r.model) for _, r in fits.iterrows() if fit_failed(r)]
        for _, r in fits.iterrows():
            if fit_failed(r):
                continue
            ls, color = styles[r.model]
            curve = r.B * np.exp(-r.alpha * n) + np.nan_to_num(r.C) * np.exp(-np.nan_to_num(r.gamma) * n) + r.A
            ax.plot(n, curve, ls=ls, color=color, lw=1.6 if r.selected else 0.9,
                    label=f"{typeset(r.model)}: EPS {100 * r.eps:.2f} %, $A$ = {r.A:.2f}"
                    + (" (used)" if r.selected else ""))
        ax.axhline(1 / 3, color="0.6", lw=0.6, ls=":", label="$A = 1/3$")
        ax.set_title(f"{NAMES[target]}, {spec[0]}" + (f", $Q_a$ {ENVELOPES[spec[2]]}" if spec[2] != "none" else "")
                     + f", $t_s$ = {d.ts_ns.iloc[0]:g} ns\n" + (f"{len(failed)} of {len(fits)} fits failed, not shown"
                                                              if failed else f"all {len(fits)} fits converged"),
                     fontsize=7.5)
        ax.set_xlabel(r"number of $\pi/2$ pulses $N_{\pi/2}$")
        ax.legend(frameon=False, fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    axes[0].set_ylabel(r"sequence fidelity $\overline{\mathcal{F}}$")
    fig.tight_layout()
    return fig


VARIANTS = {"full": ("full model", "#1f77b4"), "coherent": ("decoherence off (coherent errors)", "#ff7f0e"),
            "decoherence_limit": ("ideal gates + decoherence (limit)", "#2ca02c")}


def _pulse_name(envelope: str, parameters: str) -> str:
    return typeset(envelope) + ("" if envelope == "drag" else f" ({typeset(parameters)})")


def budget_label(r: pd.Series) -> str:
    """A short typeset name of a budget row's case."""
    mine = f"{NAMES[r.target]} {_pulse_name(r.target_envelope, r.target_parameters)}"
    if r["mode"] == "standard":
        return mine
    other = NAMES["qa" if r.target == "qb" else "qb"]
    return f"{mine}, alternating with {other} {_pulse_name(r.other_envelope, r.other_parameters)}"


def plot_budget(budget: pd.DataFrame):
    """EPS per case (rows) for the three variants (bars, 95 % bootstrap intervals), at each case's shortest t_s."""
    cases = budget.drop_duplicates(["target", "mode", "target_envelope", "target_parameters", "other_envelope",
                                    "other_parameters"])
    fig, ax = plt.subplots(figsize=(7.5, 0.42 * len(cases) + 1.4))
    y = np.arange(len(cases))
    for j, (variant, (label, color)) in enumerate(VARIANTS.items()):
        vals, lows, highs = [], [], []
        for _, c in cases.iterrows():
            sel = budget[(budget.target == c.target) & (budget["mode"] == c["mode"])
                         & (budget.target_envelope == c.target_envelope) & (budget.target_parameters == c.target_parameters)
                         & (budget.other_envelope == c.other_envelope) & (budget.other_parameters == c.other_parameters)
                         & (budget.variant == variant)]
            r = sel.iloc[0] if len(sel) else pd.Series({"eps": np.nan, "eps_ci_low": np.nan, "eps_ci_high": np.nan})
            vals.append(100 * r.eps)
            lows.append(100 * r.eps_ci_low)
            highs.append(100 * r.eps_ci_high)
        vals, lows, highs = map(np.asarray, (vals, lows, highs))
        err = np.vstack([vals - lows, highs - vals]).clip(min=0)
        ax.barh(y + (j - 1) * 0.27, vals, height=0.27, color=color, label=label, xerr=err,
                error_kw={"lw": 0.7, "capsize": 1.5, "ecolor": "0.2"})
    ax.errorbar([], [], xerr=[], ls="none", color="0.2", lw=0.7, capsize=1.5, label="95 % bootstrap interval")
    ax.set_yticks(y, [f"{budget_label(c)}, $t_s$ = {c.ts_ns:g} ns" for _, c in cases.iterrows()], fontsize=6.5)
    ax.invert_yaxis()
    ax.set_xlabel("error per step (%)")
    ax.set_xscale("log")
    ax.legend(frameon=False, fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2)
    fig.tight_layout()
    return fig


def plot_noise(scan: pd.DataFrame, fit: dict):
    """Q_b baseline EPS against the correlation time tau_c of its low-frequency noise, quasi-static at the right."""
    fig, ax = plt.subplots(figsize=(4.8, 3.4))
    finite = scan.dropna(subset=["tau_c_us"])
    ok = finite.dropna(subset=["eps"])
    err = np.vstack([ok.eps - ok.eps_ci_low, ok.eps_ci_high - ok.eps]).clip(min=0)
    ax.errorbar(ok.tau_c_us, 100 * ok.eps, yerr=100 * err, marker="o", ms=3.5, lw=0.8, capsize=1.5,
                label=r"correlated (telegraph ensemble), Table S2 kept")
    qs = scan[scan.tau_c_us.isna()]
    if len(qs) and np.isfinite(qs.eps.iloc[0]):
        ax.axhline(100 * qs.eps.iloc[0], color="#9467bd", ls=":", lw=1,
                   label=f"quasi-static: {100 * qs.eps.iloc[0]:.2f} %")
    bad = finite[finite.eps.isna()]
    if len(bad):
        ax.axvspan(ax.get_xlim()[0], bad.tau_c_us.max(), color="0.9", label="no white part $\\geq 0$ fits Table S2")
    ax.axhline(100 * fit["target_eps"], color="#d62728", lw=0.8, ls="--", label=f"measured {100 * fit['target_eps']:g} %")
    ax.axvline(fit["qb"], color="#d62728", lw=0.8, label=f"fitted $\\tau_c$ = {fit['qb']:.3g} $\\mu$s")
    ax.set_xscale("log")
    ax.set_xlabel(r"correlation time $\tau_c$ ($\mu$s)")
    ax.set_ylabel(f"$Q_b$ standard-RB EPS at $t_s$ = {scan.ts_ns.iloc[0]:g} ns (%)")
    ax.legend(frameon=False, fontsize=6)
    fig.tight_layout()
    return fig
