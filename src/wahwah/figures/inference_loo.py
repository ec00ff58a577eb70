"""Figure of the leave-one-group-out / discrepancy study: each variant's posterior, the dropped group's chi2,
the held-out predictions with their intervals, the discrepancy's inflations and the profile along one parameter.
:func:`loo_frame` is the figure's tidy data."""

from __future__ import annotations

import numpy as np
import pandas as pd

from matplotlib.ticker import MaxNLocator, NullFormatter

from wahwah.figures.style import plt, typeset

QUANTITY_LABEL = {
    "rb_qb_alt_drag_eps": "alternating EPS of $Q_b$, $Q_a$ DRAG (fraction)",
    "rb_qb_alt_wahwah_eps": "alternating EPS of $Q_b$, $Q_a$ Wah-Wah (fraction)",
    "rb_qb_alt_drag_A": r"$A$ of $Q_b$, $Q_a$ DRAG (leakage fit)",
    "rb_qb_baseline_eps": "standard EPS of $Q_b$ (fraction)",
    "rb_qa_baseline_eps": "standard EPS of $Q_a$ (fraction)",
    "qpt_drag_shortfall": r"QPT shortfall $F_\mathrm{gate}$, $Q_a$ DRAG",
    "qpt_wahwah_max_diff": r"QPT $|\Delta F_\mathrm{gate}|$, $Q_a$ Wah-Wah",
}
INFLATION_CAP = 20.0  # the inflation panel's upper limit
STYLE = {"all": {"marker": "s", "color": "#d62728", "label": "all groups (calibrated)"},
         "drop": {"marker": "o", "color": "#1f77b4", "label": "one group left out"},
         "discrepancy": {"marker": "D", "color": "#2ca02c", "label": "discrepancy (inflated sigmas)"}}


def _kind(variant: str) -> str:
    return "drop" if variant.startswith("drop_") else variant


SHORT = {"fig2": "Fig. 2", "figS2": "Fig. S2", "figS3": "Fig. S3 (notches)", "bias23": "bias points 2-3",
         "phase_qb": "$Q_b$ phases", "phase_qa": "$Q_a$ phases", "beta": r"Table S3's DRAG $\beta$"}


def variant_label(row) -> str:
    """Tick label of a variant: 'all groups', 'without <group>', 'discrepancy'."""
    if row["variant"] == "all":
        return "all groups"
    g = row["dropped_group"]
    return f"without {SHORT.get(g, g)}" if isinstance(g, str) and g else "discrepancy"


def loo_frame(table: pd.DataFrame, profile: pd.DataFrame, posterior: dict, paper: dict[str, float]) -> pd.DataFrame:
    """Tidy rows (panel, variant, label, kind, value, low, high, unit, reference) of every panel."""
    rows = []
    for r in table.to_dict("records"):
        base = {"variant": r["variant"], "label": variant_label(r), "kind": _kind(r["variant"])}
        for j, n in enumerate(posterior["parameters"]):
            m, s = r[f"mean_{n}"], r[f"sd_{n}"]
            rows.append({**base, "panel": n, "value": m, "low": m - s, "high": m + s, "unit": posterior["unit"][j],
                         "reference": posterior["prior_centre"][j], "reference_sd": posterior["prior_width"][j]})
        if isinstance(r["dropped_group"], str) and r["dropped_group"]:
            rows.append({**base, "panel": "chi2_dropped", "value": r["chi2_dropped"], "low": np.nan, "high": np.nan,
                         "unit": "1", "reference": r["n_dropped"], "reference_sd": np.nan})
        for q, label in QUANTITY_LABEL.items():
            rows.append({**base, "panel": q, "value": r[q], "low": r[f"{q}_ci68_low"], "high": r[f"{q}_ci68_high"],
                         "unit": "1", "reference": paper.get(q, np.nan), "reference_sd": np.nan})
        if r["variant"] == "discrepancy":
            for g in [c[len("inflation_"):] for c in table.columns if c.startswith("inflation_")]:
                if np.isfinite(r[f"inflation_{g}"]):
                    u, su = np.log(r[f"inflation_{g}"]), r[f"log_inflation_sd_{g}"]
                    rows.append({**base, "panel": "inflation", "label": SHORT.get(g, g), "value": r[f"inflation_{g}"],
                                 "low": np.exp(max(u - su, 0.0)), "high": np.exp(u + su), "unit": "1",
                                 "reference": 1.0, "reference_sd": np.nan})
    prof = profile[profile.kind == "profile"].sort_values("value")
    for kind, d in (("profile", prof), ("free_fit_from_valley", profile[profile.kind == "free_fit_from_valley"])):
        rows += [{"panel": "profile", "variant": "all", "label": kind, "kind": kind, "value": v, "low": np.nan,
                  "high": np.nan, "unit": "", "reference": c, "reference_sd": np.nan, "parameter": p}
                 for v, c, p in zip(d.value, d.delta_cost, d.parameter)]
    return pd.DataFrame(rows)


def _variant_panel(ax, d: pd.DataFrame, order: list[str], handles: dict):
    y = {v: k for k, v in enumerate(order)}
    for r in d.itertuples():
        st = STYLE[r.kind]
        h = ax.errorbar(r.value, y[r.variant], xerr=[[max(r.value - r.low, 0)], [max(r.high - r.value, 0)]]
                        if np.isfinite(r.low) else None, fmt=st["marker"], color=st["color"], ms=4, capsize=2,
                        label=st["label"])
        handles.setdefault(st["label"], h)
    ax.set_ylim(len(order) - 0.5, -0.5)


def plot_loo(data: pd.DataFrame):
    """4 x 4 panels: the six parameters, the seven held-out numbers, the dropped group's chi2, the inflations,
    the profile; the variants down the y axis (labelled in the first column)."""
    variants = data[data.panel != "profile"].drop_duplicates("variant")
    order, labels = list(variants.variant), list(variants.label)
    params = [p for p in dict.fromkeys(data.panel) if p not in QUANTITY_LABEL
              and p not in ("chi2_dropped", "inflation", "profile")]
    panels = params + list(QUANTITY_LABEL) + ["chi2_dropped", "inflation", "profile"]
    fig, axes = plt.subplots(4, 4, figsize=(12.0, 11.0), constrained_layout=True)
    axes = axes.ravel()
    handles = {}
    for k, (ax, panel) in enumerate(zip(axes, panels)):
        d = data[data.panel == panel]
        if panel == "profile":
            p = d[d.kind == "profile"]
            h = ax.semilogy(p.value, np.maximum(p.reference, 1e-2), "k.-", label="profile (others re-fitted)")[0]
            handles.setdefault(h.get_label(), h)
            f = d[d.kind == "free_fit_from_valley"]
            if len(f):
                h = ax.semilogy(f.value, np.maximum(f.reference, 1e-2), "v", color="#ff7f0e", ms=6,
                                label="free fit from a side valley")[0]
                handles.setdefault(h.get_label(), h)
            name = p.parameter.iloc[0] if len(p) else ""
            ax.set_xlabel(f"{typeset(name)} (dimensionless)" if name.startswith("lambda") else typeset(name))
            ax.set_ylabel(r"$-\Delta \log$ posterior (nats)")
            continue
        if panel == "inflation":
            yy = np.arange(len(d))
            high = np.minimum(d.high, INFLATION_CAP)  # a group at its bound has a Laplace sd of little meaning
            h = ax.errorbar(d.value, yy, xerr=[np.maximum(d.value - d.low, 0), np.maximum(high - d.value, 0)],
                            fmt="D", color=STYLE["discrepancy"]["color"], ms=4, capsize=2,
                            label=STYLE["discrepancy"]["label"])
            handles.setdefault(STYLE["discrepancy"]["label"], h)
            ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
            ax.set_yticks(yy, list(d.label), fontsize=7)
            ax.set_ylim(len(d) - 0.5, -0.5)
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.set_xlim(0.8, INFLATION_CAP * 1.25)
            ax.set_xlabel(f"inflation $s_g$ of the sigmas (ratio; bars cut at {INFLATION_CAP:g})", fontsize=8)
            continue
        _variant_panel(ax, d, order, handles)
        ax.set_yticks(range(len(order)), labels if k % 4 == 0 else [""] * len(order), fontsize=7)
        if panel in params:
            r = d.iloc[0]
            h = ax.axvspan(r.reference - r.reference_sd, r.reference + r.reference_sd, color="0.85",
                           label="prior: centre $\\pm$ 1 sd")
            handles.setdefault("prior: centre $\\pm$ 1 sd", h)
            ax.set_xlabel(f"{typeset(panel)} ({'dimensionless' if r.unit in ('', '1') else r.unit})")
        elif panel == "chi2_dropped":
            n = d.set_index("variant").reference
            h = ax.plot(n.to_numpy(), [order.index(v) for v in n.index], "|", color="k", ms=10,
                        label="number of dropped observations")[0]
            handles.setdefault(h.get_label(), h)
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.set_xlabel(r"dropped group's $\chi^2$, predicted (number)", fontsize=8)
        else:
            ref = d.reference.iloc[0]
            if np.isfinite(ref):
                h = ax.axvline(ref, color="k", ls="--", lw=0.8, label="paper")
                handles.setdefault("paper", h)
            ax.set_xlabel(QUANTITY_LABEL[panel], fontsize=8)
            ax.xaxis.set_major_locator(MaxNLocator(4))
    for ax in axes[len(panels):]:
        ax.set_axis_off()
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=4, frameon=False,
               bbox_to_anchor=(0.5, -0.04))
    return fig
