"""Figures of the inference stage: priors and posteriors with the likelihood profile, predictions of both
models against the paper, and the sensitivity (tornado) chart. Each ``*_frame`` is the figure's tidy data."""

from __future__ import annotations

import numpy as np
import pandas as pd

import re

from wahwah.figures.style import annotate_apart, panel_letter, plt, typeset

MODEL_STYLE = {"supplement": {"marker": "o", "mfc": "white", "color": "#7f7f7f", "label": "supplement model"},
               "calibrated": {"marker": "s", "color": "#d62728", "label": "calibrated model"}}
ROLE_LABEL = {"train": "train (fitted)", "held_out": "held out (predicted)"}


ANGLES = {"pi": r"$\pi$", "pi2": r"$\pi/2$"}
TRANSMONS = {"qa": "$Q_a$", "qb": "$Q_b$"}
OTHER = {"qa": "$Q_b$", "qb": "$Q_a$"}
FAMILIES = {"drag": "DRAG", "wahwah": "Wah-Wah"}
MAX_P2B = r"$\max_\varphi P_2^b$"
F_GATE = r"$F_\mathrm{gate}$"
# quantity names of the inference and prediction tables -> typeset words (a pattern's groups fill its label)
QUANTITY_PATTERNS = [
    (r"fig2_drag_pi_leaked_fraction", lambda: r"Fig. 2: leaked fraction, DRAG $\pi$"),
    (r"fig(2|S2)_(drag|wahwah)_(pi|pi2)_P2(a|b)",
     lambda f, fam, a, t: f"Fig. {f}: $P_2^{t}$, {FAMILIES[fam]} {ANGLES[a]}"),
    (r"figS3_(pi|pi2)_max_P2b", lambda a: f"Fig. S3: {MAX_P2B}, Table S3 {ANGLES[a]}"),
    (r"bias(\d)_(drag|wahwah)_(pi|pi2)_max_P2b",
     lambda b, fam, a: f"bias point {b}: {MAX_P2B}, {FAMILIES[fam]} {ANGLES[a]}"),
    (r"phase_(qa|qb)_(drag|wahwah)_(pi|pi2)_deg",
     lambda q, fam, a: f"{TRANSMONS[q]} phase per {OTHER[q]} {FAMILIES[fam]} {ANGLES[a]} (deg)"),
    (r"beta_(qa|qb)_drag_tg(\d+)_ns", lambda q, tg: rf"$\beta$ of {TRANSMONS[q]} DRAG, $t_g$ = {tg} ns (ns)"),
    (r"rb_(qa|qb)_baseline_eps", lambda q: f"RB {TRANSMONS[q]} alone: EPS"),
    (r"rb_(qa|qb)_intercept", lambda q: f"RB {TRANSMONS[q]} alone: EPS at $t_s$ = 0"),
    (r"rb_(qa|qb)_standard_A", lambda q: f"RB {TRANSMONS[q]} alone: $A$"),
    (r"rb_qb_alt_drag_A", lambda: "RB $Q_b$, $Q_a$ DRAG alternating: $A$ (leakage fit)"),
    (r"rb_qb_alt_(drag|wahwah)_(eps|A)(_leakage)?",
     lambda fam, x, leak: f"RB $Q_b$, $Q_a$ {FAMILIES[fam]} alternating: {'EPS' if x == 'eps' else '$A$'}"
                          + (" (leakage fit)" if leak else "")),
    (r"rb_qa_alt_wahwah_eps", lambda: "RB $Q_a$ Wah-Wah, $Q_b$ alternating: EPS"),
    (r"qpt_wahwah_max_diff", lambda: r"QPT: max $|\Delta F_\mathrm{gate}|$, Wah-Wah to true idling"),
    (r"qpt_drag_(F1|F2)?_?shortfall",
     lambda f: f"QPT: {f'$F_{f[1]}$' if f else F_GATE} shortfall under $Q_a$ DRAG"),
    (r"qpt_drag_P_leak", lambda: r"QPT: $P_\mathrm{leak}$ under $Q_a$ DRAG"),
]

def quantity_label(name: str) -> str:
    """The typeset words of a quantity name of the prediction tables (:data:`QUANTITY_PATTERNS`; else
    :func:`~wahwah.figures.style.typeset`)."""
    for pattern, label in QUANTITY_PATTERNS:
        m = re.fullmatch(pattern, name)
        if m:
            return label(*m.groups())
    return typeset(name)


def _gauss(x: np.ndarray, mean: float, sd: float) -> np.ndarray:
    return np.exp(-0.5 * ((x - mean) / sd) ** 2) / (sd * np.sqrt(2 * np.pi))


def posterior_frame(table: pd.DataFrame, samples: pd.DataFrame, profile: pd.DataFrame) -> pd.DataFrame:
    """Tidy curves: prior and Laplace posterior densities per parameter, the importance-weighted
    posterior sample (its weight per draw), and the profile (delta cost, and the Laplace parabola)."""
    rows = []
    imp = samples[samples.stage == "importance"]
    for r in table.itertuples():
        lo = min(r.prior_centre - 3 * r.prior_width, r.posterior_mean - 4 * r.posterior_sd)
        hi = max(r.prior_centre + 3 * r.prior_width, r.posterior_mean + 4 * r.posterior_sd)
        x = np.linspace(lo, hi, 400)
        for curve, y in (("prior", _gauss(x, r.prior_centre, r.prior_width)),
                         ("posterior_laplace", _gauss(x, r.posterior_mean, r.posterior_sd))):
            rows.append(pd.DataFrame({"panel": r.parameter, "curve": curve, "x": x, "y": y, "unit": r.unit}))
        rows.append(pd.DataFrame({"panel": r.parameter, "curve": "importance_draw", "x": imp[r.parameter].to_numpy(),
                                  "y": imp.weight.to_numpy(), "unit": r.unit}))
    for curve, col in (("profile_delta_cost", "delta_cost"), ("laplace_delta_cost", "laplace_delta_cost")):
        rows.append(pd.DataFrame({"panel": "profile_" + profile.parameter.iloc[0], "curve": curve,
                                  "x": profile.value.to_numpy(), "y": profile[col].to_numpy(), "unit": ""}))
    return pd.concat(rows, ignore_index=True)


def _with_unit(name: str, unit: str) -> str:
    return f"{typeset(name)} ({'dimensionless' if unit in ('', '1') else unit})"


def plot_posteriors(data: pd.DataFrame):
    """One panel per parameter (prior, Laplace posterior, weighted draws) and the likelihood profile; the legend
    in the grid's spare cell."""
    panels = list(dict.fromkeys(data.panel))
    ncol = 4
    nrow = int(np.ceil((len(panels) + 1) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(10.0, 2.5 * nrow))
    axes = np.atleast_1d(axes).ravel()
    handles = {}
    for ax, panel in zip(axes, panels):
        d = data[data.panel == panel]
        if panel.startswith("profile_"):
            prof = d[d.curve == "profile_delta_cost"].sort_values("x")
            lap = d[d.curve == "laplace_delta_cost"].sort_values("x")
            ax.semilogy(prof.x, np.maximum(prof.y, 1e-3), "k.-", label="profile (others re-fitted)")
            ax.semilogy(lap.x, np.maximum(lap.y, 1e-3), "r--",
                        label=r"Laplace: $(x - \bar{x})^2 / 2\sigma^2$")
            name = panel[len("profile_"):]
            unit = data[data.panel == name].unit.iloc[0] if (data.panel == name).any() else ""
            ax.set_xlabel(_with_unit(name, unit))
            ax.set_ylabel(r"$-\Delta \log$ posterior (nats)")
            ax.set_title("likelihood profile", fontsize=8)
        else:
            for curve, style in (("prior", {"color": "#7f7f7f", "ls": "--", "label": "prior"}),
                                 ("posterior_laplace", {"color": "#d62728", "label": "posterior (Laplace)"})):
                c = d[d.curve == curve]
                ax.plot(c.x, c.y / c.y.max(), **style)
            draws = d[d.curve == "importance_draw"]
            if len(draws):
                ax.hist(draws.x, bins=15, weights=draws.y, density=False, color="#d62728", alpha=0.25,
                        label="importance draws (weighted)")
            ax.set_xlabel(_with_unit(panel, d.unit.iloc[0]))
            ax.set_yticks([])
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    for ax in axes[len(panels):]:
        ax.set_axis_off()
    axes[len(panels)].legend(list(handles.values()), list(handles), frameon=False, loc="center", fontsize=8)
    fig.tight_layout()
    return fig


def predictions_frame(predictions: pd.DataFrame) -> pd.DataFrame:
    """Tidy: per quantity and model, the value, its interval, the paper's value and the pull (model - paper)/sd."""
    rows = []
    for r in predictions.itertuples():
        for model in ("supplement", "calibrated"):
            value = getattr(r, f"{model}_value")
            lo = r.calibrated_ci68_low if model == "calibrated" else np.nan
            hi = r.calibrated_ci68_high if model == "calibrated" else np.nan
            sd = r.paper_uncertainty
            rows.append({"quantity": r.quantity, "role": r.role, "model": model, "value": value, "ci68_low": lo,
                         "ci68_high": hi, "paper_value": r.paper_value, "paper_uncertainty": sd,
                         "pull": (value - r.paper_value) / sd if np.isfinite(sd) and sd > 0 else np.nan,
                         "pull_low": (lo - r.paper_value) / sd if np.isfinite(sd) and sd > 0 else np.nan,
                         "pull_high": (hi - r.paper_value) / sd if np.isfinite(sd) and sd > 0 else np.nan,
                         "unit": r.unit})
    return pd.DataFrame(rows)


def plot_predictions(data: pd.DataFrame, reference: str = "paper", model_labels: dict | None = None):
    """(a) Pull of every quantity with a paper value, both models, train and held out apart; (b) parity of the
    held-out RB error rates (log axes, paper error bars and the calibrated model's 68 % interval), left out
    when there are none. ``reference`` names what the values are compared with ("paper"; a chip's
    calibration: "measured"), ``model_labels`` the two models' legend labels (default ``MODEL_STYLE``'s)."""
    styles = {m: {**s, "label": (model_labels or {}).get(m, s["label"])} for m, s in MODEL_STYLE.items()}
    whose = "paper's" if reference == "paper" else f"{reference} value's"
    quoted = data[np.isfinite(data.pull)]
    names = list(dict.fromkeys(quoted.sort_values("role", kind="stable", key=lambda s: s != "train").quantity))
    eps = data[(data.role == "held_out") & data.quantity.str.contains("eps") & (data.paper_value > 0)]
    height = 0.22 * len(names) + 1.6
    if len(eps):
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.0, height), gridspec_kw={"width_ratios": [1.4, 1]})
    else:
        fig, ax = plt.subplots(figsize=(8.5, height))
    y = {n: i for i, n in enumerate(names)}
    for model, style in styles.items():
        d = quoted[quoted.model == model]
        yy = np.array([y[n] for n in d.quantity]) + (0.15 if model == "calibrated" else -0.15)
        ax.plot(np.clip(d.pull, -12, 12), yy, ls="none", ms=4, **style)
        if model == "calibrated":  # the 68 % interval (it need not straddle the point: see docs/modelling/inference.md)
            ax.hlines(yy, np.clip(d.pull_low, -12, 12), np.clip(d.pull_high, -12, 12), color=style["color"], lw=1)
    ax.axvspan(-1, 1, color="#2ca02c", alpha=0.12, label=f"within the {whose} 1 sd")
    train_end = sum(quoted[quoted.model == "calibrated"].role == "train") - 0.5
    if train_end < len(names) - 1:  # some rows are held out
        ax.axhline(train_end, color="k", lw=0.6)
        # the y axis is inverted: "bottom" puts a label above the line, "top" below it
        ax.text(12.3, train_end - 0.15, ROLE_LABEL["train"], ha="right", va="bottom", fontsize=7)
        ax.text(12.3, train_end + 0.15, ROLE_LABEL["held_out"], ha="right", va="top", fontsize=7)
    ax.set_yticks(range(len(names)), [quantity_label(n) for n in names], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(-12.5, 12.5)
    ax.set_xlabel(rf"pull: (model $-$ {reference}) / {whose} uncertainty (clipped at $\pm$12)")
    interval = plt.Line2D([], [], color=MODEL_STYLE["calibrated"]["color"], lw=1,
                          label="68 % interval (calibrated)")
    # two panels, the paper's data: upper left, where the train rows' pulls (within a few sd) leave room;
    # one panel (a chip's calibration, any pulls): outside, to the right
    place = {"loc": "upper left"} if len(eps) else {"loc": "upper left", "bbox_to_anchor": (1.02, 1.0)}
    ax.legend(handles=[*ax.get_legend_handles_labels()[0], interval], frameon=False, fontsize=7, **place)
    panel_letter(ax, "a")
    if not len(eps):
        fig.tight_layout()
        return fig
    for model, style in styles.items():
        d = eps[eps.model == model]
        bx.errorbar(d.paper_value, d.value, xerr=d.paper_uncertainty, ls="none", ms=4, capsize=2, **style)
        if model == "calibrated":
            bx.vlines(d.paper_value, d.ci68_low, d.ci68_high, color=style["color"], lw=1)
    lim = [2e-3, 0.3]
    bx.plot(lim, lim, "k:", lw=0.8, label="model = paper")
    bars = [plt.Line2D([], [], ls="none", marker="_", ms=8, mew=1, color="0.3",
                       label="horizontal bars: the paper's 1 sd"),
            plt.Line2D([], [], ls="none", marker="|", ms=8, mew=1, color=MODEL_STYLE["calibrated"]["color"],
                       label="vertical line: calibrated 68 % interval")]
    bx.legend(handles=[*bx.get_legend_handles_labels()[0], *bars], frameon=False, fontsize=7, loc="upper left")
    panel_letter(bx, "b")
    bx.set(xscale="log", yscale="log", xlim=lim, ylim=lim, xlabel="paper EPS (fraction)", ylabel="model EPS (fraction)",
           title="held-out RB error per step")
    fig.tight_layout()
    short = {r.quantity: quantity_label(r.quantity).removeprefix("RB ").replace(": EPS", "").replace(" alternating", " alt.")
             for r in eps.itertuples()}
    annotate_apart(bx, [(short[r.quantity], (r.paper_value, r.value)) for r in eps[eps.model == "calibrated"].itertuples()])
    return fig


def plot_sensitivity(data: pd.DataFrame):
    """Tornado chart: per headline number, its change at prior centre -1 / +1 prior width of each parameter
    (the two bars side by side in each parameter's row, so neither hides the other)."""
    quantities = list(dict.fromkeys(data.quantity))
    ncol = 2
    nrow = int(np.ceil(len(quantities) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(9.5, 1.75 * nrow + 0.8))
    axes = np.atleast_1d(axes).ravel()
    for ax, q in zip(axes, quantities):
        d = data[data.quantity == q].copy()
        d["range"] = (d.delta_plus - d.delta_minus).abs()
        d = d.sort_values("range")
        yy = np.arange(len(d))
        ax.barh(yy - 0.2, d.delta_minus, height=0.4, color="#1f77b4", label="prior centre $-$1 prior width")
        ax.barh(yy + 0.2, d.delta_plus, height=0.4, color="#d62728", label="prior centre $+$1 prior width")
        ax.axvline(0, color="k", lw=0.6)
        ax.set_yticks(yy, [typeset(v) for v in d.parameter], fontsize=6)
        ax.xaxis.set_major_locator(plt.MaxNLocator(4))
        unit = d.unit.iloc[0]
        unit = "dimensionless" if unit in ("1", "") else unit
        ax.set_xlabel(f"change ({unit})", fontsize=7)
        ax.set_title(f"{quantity_label(q).removesuffix(f' ({unit})')} (centre {d.value_centre.iloc[0]:.3g}"
                     f"{'' if unit == 'dimensionless' else ' ' + unit})", fontsize=7)
    for ax in axes[len(quantities):]:
        ax.set_visible(False)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, frameon=False, fontsize=7)
    fig.tight_layout(rect=(0, 0.35 / (1.75 * nrow + 0.8), 1, 1))
    return fig
