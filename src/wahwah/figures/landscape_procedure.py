"""Figure figS3_measured_procedure: the simulated Fig. S3 maps beside the same maps by the measured maps' procedure.

Fig. S3 (a, c) (measured) were taken with beta optimised at the two ends of the f_m range
only and interpolated linearly in omega_m at fixed A_m, and with 80 phases; the simulated
maps (b, d) calibrate beta at every point (200 phases). Rows: pi, pi/2. Columns: the
simulated map, the procedure's map, log10 of their ratio, and the procedure's beta minus
the calibrated one (the cause). Circles: Table S3's manual optima.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm, TwoSlopeNorm
from matplotlib.patches import Patch

from wahwah.figures.landscape import THETA_LABELS
from wahwah.figures.style import panel_letter

COLUMNS = ["bias_point", "tg_ns", "theta", "map", "beta", "n_phases", "Am", "fm_MHz", "max_P2b", "beta_ns",
           "A_theta_MHz", "gate_error", "valid"]
MAPS = {  # the maps of the CSV: which beta and which phase grid
    "simulated": "beta calibrated at every point, the panel's phases (the figS3 data)",
    "measured_procedure": "beta linear in f_m between the calibrated ends, the procedure's phases",
    "procedure_beta_only": "beta as the procedure, the panel's phases",
    "procedure_phases_only": "beta calibrated, the procedure's phases",
}


def procedure_frame(keys: dict, simulated: dict, measured: dict, n_phases: dict) -> pd.DataFrame:
    """Tidy rows (:data:`COLUMNS`) of one theta: the four maps of :data:`MAPS` on the grid.

    ``simulated``: arrays of :func:`wahwah.control.landscape.landscape` (with Am, fm_MHz);
    ``measured``: those of :func:`wahwah.experiments.measured_landscape.measured_procedure`;
    ``n_phases``: {"panel": ..., "procedure": ...}. Pulse columns (beta, A_theta, gate
    error, valid) are those of the map's pulses; max_P2b is NaN where they are invalid.
    """
    am, fm = np.meshgrid(simulated["Am"], simulated["fm_MHz"], indexing="ij")
    maps = {"simulated": ("calibrated", simulated, simulated["max_P2b"], n_phases["panel"]),
            "measured_procedure": ("interpolated", measured, measured["max_P2b"], n_phases["procedure"]),
            "procedure_beta_only": ("interpolated", measured, measured["max_P2b_panel_phases"], n_phases["panel"]),
            "procedure_phases_only": ("calibrated", simulated, measured["max_P2b_calibrated_procedure_phases"],
                                      n_phases["procedure"])}
    frames = []
    for name, (beta, pulse, p2b, phases) in maps.items():
        valid = np.asarray(pulse["valid"], bool).ravel()
        frames.append(pd.DataFrame({
            **keys, "map": name, "beta": beta, "n_phases": int(phases), "Am": am.ravel(), "fm_MHz": fm.ravel(),
            "max_P2b": np.where(valid, np.asarray(p2b, float).ravel(), np.nan),
            "beta_ns": pulse["beta_ns"].ravel(), "A_theta_MHz": pulse["A_theta_MHz"].ravel(),
            "gate_error": pulse["gate_error"].ravel(), "valid": valid}))
    return pd.concat(frames, ignore_index=True)[COLUMNS]


def _grid(sel: pd.DataFrame, column: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    am, fm = np.sort(sel.Am.unique()), np.sort(sel.fm_MHz.unique())
    return am, fm, sel.pivot(index="fm_MHz", columns="Am", values=column).loc[fm, am].to_numpy()


def comparison(data: pd.DataFrame, theta: str) -> dict[str, np.ndarray]:
    """(fm, Am) arrays of one theta: each map's max_P2b, log10 procedure / simulated, and beta difference."""
    sel = data[data.theta == theta]
    out = {}
    for name in MAPS:
        am, fm, out[name] = _grid(sel[sel["map"] == name], "max_P2b")
    _, _, beta_proc = _grid(sel[sel["map"] == "measured_procedure"], "beta_ns")
    _, _, beta_cal = _grid(sel[sel["map"] == "simulated"], "beta_ns")
    out.update(Am=am, fm_MHz=fm, dbeta_ns=beta_proc - beta_cal,
               dlog=np.log10(out["measured_procedure"] / out["simulated"]),
               dlog_beta=np.log10(out["procedure_beta_only"] / out["simulated"]),
               dlog_phases=np.log10(out["procedure_phases_only"] / out["simulated"]))
    return out


def summary(data: pd.DataFrame, table: list[dict] = ()) -> pd.DataFrame:
    """One row per theta: how the procedure changes the map (decades, log10 procedure / simulated).

    Over the points valid in both maps: median, 5 % and 95 % quantiles, min, max; the
    share of points where the procedure's map lies lower; the largest change from beta
    alone and from the phase grid alone; each map's minimum; the values at Table S3's
    point (nearest grid point).
    """
    rows = []
    for theta in THETA_LABELS:
        if theta not in set(data.theta):
            continue
        c = comparison(data, theta)
        d = c["dlog"][np.isfinite(c["dlog"])]
        row = {"theta": theta, "points": d.size, "median_dlog10": np.median(d),
               "q05_dlog10": np.quantile(d, 0.05), "q95_dlog10": np.quantile(d, 0.95), "min_dlog10": d.min(),
               "max_dlog10": d.max(), "share_lower": float(np.mean(d < 0)),
               "max_abs_dlog10_beta_only": np.nanmax(np.abs(c["dlog_beta"])),
               "max_abs_dlog10_phases_only": np.nanmax(np.abs(c["dlog_phases"])),
               "min_P2b_simulated": np.nanmin(c["simulated"]), "min_P2b_procedure": np.nanmin(c["measured_procedure"]),
               "max_abs_dbeta_ns": np.nanmax(np.abs(c["dbeta_ns"]))}
        for r in table:
            if r["theta"] == theta:
                i = int(np.argmin(np.abs(c["fm_MHz"] - r["fm_MHz"])))
                j = int(np.argmin(np.abs(c["Am"] - r["Am"])))
                row.update(table_S3_Am=c["Am"][j], table_S3_fm_MHz=c["fm_MHz"][i],
                           table_S3_P2b_simulated=c["simulated"][i, j],
                           table_S3_P2b_procedure=c["measured_procedure"][i, j])
        rows.append(row)
    return pd.DataFrame(rows)


def _note(ax, text: str) -> None:
    ax.text(0.03, 0.97, text, transform=ax.transAxes, ha="left", va="top", fontsize=7,
            bbox={"boxstyle": "round,pad=0.2", "fc": "w", "ec": "none", "alpha": 0.8})


def plot_procedure(data: pd.DataFrame, table: list[dict] = (), vmin: float = 1e-6, dlog_max: float = 2.0,
                   dbeta_max: float = 1.2):
    """Rows pi and pi/2; columns: simulated map, procedure map, log10 of their ratio, beta difference."""
    thetas = [t for t in THETA_LABELS if t in set(data.theta)]
    fig, axes = plt.subplots(len(thetas), 4, figsize=(12.0, 3.0 * len(thetas) + 0.5), sharex=True, sharey=True,
                             constrained_layout=True, squeeze=False)
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.75")
    diverging = plt.get_cmap("RdBu_r").copy()
    diverging.set_bad("0.75")
    norm = LogNorm(vmin=vmin, vmax=1.0)
    keys = data.iloc[0]
    n_sim = int(data[data["map"] == "simulated"].n_phases.iloc[0])
    n_proc = int(data[data["map"] == "measured_procedure"].n_phases.iloc[0])
    titles = ["simulated:\n" + rf"$\beta$ calibrated everywhere, {n_sim} $\phi$",
              "procedure:\n" + rf"$\beta$ linear in $\omega_m$, {n_proc} $\phi$",
              r"$\log_{10}$(procedure / simulated)",
              r"$\beta_\mathrm{procedure} - \beta_\mathrm{calibrated}$"]
    for ax, title in zip(axes[0], titles):
        ax.set_title(title, fontsize=8)
    for row, theta in zip(axes, thetas):
        c = comparison(data, theta)
        am, fm = c["Am"], c["fm_MHz"]
        images = []
        for ax, name in zip(row[:2], ("simulated", "measured_procedure")):
            values = np.ma.masked_invalid(np.clip(c[name], vmin, None))
            images.append(ax.pcolormesh(am, fm, values, norm=norm, cmap=cmap, shading="nearest"))
            _note(ax, f"min {np.nanmin(c[name]):.2g}")
        d = c["dlog"]
        dimg = row[2].pcolormesh(am, fm, np.ma.masked_invalid(d), cmap=diverging, shading="nearest",
                                 norm=TwoSlopeNorm(0.0, -dlog_max, dlog_max))
        finite = d[np.isfinite(d)]
        _note(row[2], f"median {np.median(finite):+.3f}, range [{finite.min():+.2f}, {finite.max():+.2f}]\n"
                      f"phase grid alone: |.| <= {np.nanmax(np.abs(c['dlog_phases'])):.1g}")
        bimg = row[3].pcolormesh(am, fm, np.ma.masked_invalid(c["dbeta_ns"]), cmap=diverging, shading="nearest",
                                 norm=TwoSlopeNorm(0.0, -dbeta_max, dbeta_max))
        for ax in row:
            for r in table:
                if r["theta"] == theta:
                    ax.plot(r["Am"], r["fm_MHz"], "o", mfc="none", mec="k" if ax in row[2:] else "w", mew=1.3,
                            ms=8)
        row[0].set_ylabel(f"{THETA_LABELS[theta]} pulses\n" + r"$\omega_m/2\pi$ (MHz)")
        fig.colorbar(images[0], ax=row[:2], label=r"$\max_\phi P_2^b$", shrink=0.9)
        fig.colorbar(dimg, ax=row[2], label=r"$\log_{10}$ ratio (decades)", shrink=0.9, extend="both")
        fig.colorbar(bimg, ax=row[3], label=r"$\Delta\beta$ (ns)", shrink=0.9, extend="both")
    for ax in axes[-1]:
        ax.set_xlabel(r"$A_m$")
    fig.suptitle(f"Fig. S3 by the measured maps' procedure: bias point {keys.bias_point}, "
                 f"$t_g$ = {keys.tg_ns:g} ns", fontsize=9)
    for k, ax in enumerate(axes.ravel()):
        panel_letter(ax, "abcdefgh"[k])
    fig.legend(handles=[plt.Line2D([], [], ls="none", marker="o", mfc="none", mec="0.2", mew=1.3, ms=8,
                                   label="Table S3's manual optimum"),
                        Patch(color="0.75", label=r"grey: no valid pulse (no positive area, $\theta$ missed by > 10 %,"
                                                  " or gate error above the landscape's cap)")],
               loc="outside lower center", frameon=False, fontsize=7, ncol=2)
    return fig
