"""The sampling distribution of the paper's QPT comparison (issue 19, §4): F_gate(Q_a RB) - F_gate(true idle).

Each repeat's tomography is read out and inverted as the QPT stage does it (``analysis.qpt``): voltages
with shot noise through the true readout, the calibrated beta and the ideal U_n, V_m in the design
matrix, the 64 sequences' voltages averaged, then unweighted least squares (the paper's) and the CPTP
fit; ``exact`` is the sequence-averaged exact process of the repeat (no readout: what infinitely many
shots would give with the repeat's sequences). The summary puts each distribution of
dF = F_gate(scenario) - F_gate(true idle) beside the paper's "indistinguishable" (dF = 0): its
percentile, and beside the null distribution of the protocol (two independent true-idling
measurements: what "indistinguishable" can resolve).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.protocol import percentile_of
from wahwah.analysis.qpt import design_matrix, exact_transfer_matrix, f1_f2, f_gate, invert_cptp, leaked

ESTIMATORS = ("lsq", "cptp", "exact")
GRID_MEAN = -1.0  # t_idle_us of the rows that average dF over the idle grid (t_i > 0)


def repeat_fidelities(populations: np.ndarray, channel_out: np.ndarray, readout, beta_cal: np.ndarray, shots: int,
                      rng: np.random.Generator, preparations: list, pre_rotations: list,
                      estimators=ESTIMATORS) -> list[dict]:
    """F_gate, F1, F2, P_leak of one repeat per idle time and estimator (dicts with t_index, estimator).

    populations (n_seq, n_t, n_V, n_U, 3), channel_out (n_seq, n_t, 4, d, d) as ``simulate_qpt`` returns them.
    """
    design = design_matrix(beta_cal, preparations, pre_rotations)
    pinv = np.linalg.pinv(design)
    volts = readout.sample(populations, shots, rng).mean(axis=0)  # (n_t, n_V, n_U, 2): the 64 sequences averaged
    exact = exact_transfer_matrix(channel_out).mean(axis=0)  # (n_t, 9, 4)
    rows = []
    for t in range(volts.shape[0]):
        for name in estimators:
            if name == "lsq":
                r = (pinv @ volts[t].reshape(-1)).reshape(9, 4)
            elif name == "cptp":
                r = invert_cptp(volts[t], design)[0]
            else:
                r = exact[t]
            f1, f2 = f1_f2(r)
            rows.append({"t_index": t, "estimator": name, "F_gate": float(f_gate(r)), "F1": float(f1),
                         "F2": float(f2), "P_leak": float(leaked(r))})
    return rows


def with_differences(table: pd.DataFrame) -> pd.DataFrame:
    """Per-repeat rows with ``dF_gate_vs_idle`` (and dF1, dF2): the scenario minus true idling of the same repeat,
    estimator and t_i; plus one row per (scenario, repeat, estimator) with ``t_idle_us`` = ``GRID_MEAN``: the
    mean over the idle grid (t_i > 0) of each column."""
    keys = ["repeat", "estimator", "t_idle_us"]
    idle = table[table.scenario == "true_idle"].set_index(keys)[["F_gate", "F1", "F2"]]
    out = table.join(idle.add_suffix("_idle"), on=keys)
    for q in ("F_gate", "F1", "F2"):
        out[f"d{q}_vs_idle"] = out[q] - out[f"{q}_idle"]
    out = out.drop(columns=[f"{q}_idle" for q in ("F_gate", "F1", "F2")])
    value = ["F_gate", "F1", "F2", "P_leak", "dF_gate_vs_idle", "dF1_vs_idle", "dF2_vs_idle"]
    group = [c for c in ("scenario", "parameters", "tg_ns", "repeat", "estimator") if c in out]
    grid = out[out.t_idle_us > 0].groupby(group, sort=False)[value].mean().reset_index().assign(t_idle_us=GRID_MEAN)
    return pd.concat([out, grid.reindex(columns=out.columns)], ignore_index=True)


def null_differences(table: pd.DataFrame) -> pd.DataFrame:
    """The protocol's null: F_gate of true idling in repeat 2k + 1 minus that in repeat 2k (independent readouts of
    the same process), per estimator and t_i (true-idling rows of the table; the stage reads true idling out in
    twice as many repeats as the Q_a scenarios, so there are as many pairs as repeats)."""
    idle = table[table.scenario == "true_idle"]
    rows = []
    for (est, t), d in idle.groupby(["estimator", "t_idle_us"], sort=False):
        f = d.sort_values("repeat").F_gate.to_numpy()
        m = len(f) // 2
        for k in range(m):
            rows.append({"estimator": est, "t_idle_us": t, "pair": k, "dF_gate_null": f[2 * k + 1] - f[2 * k]})
    return pd.DataFrame(rows)


def max_abs(frame: pd.DataFrame, column: str, by: list[str]) -> pd.Series:
    """max over the idle grid (t_i > 0) of |``column``| per group ``by`` (the scorecard's statistic)."""
    return frame[frame.t_idle_us > 0].groupby(by)[column].apply(lambda x: x.abs().max())


def summarise(dist: pd.DataFrame) -> pd.DataFrame:
    """Per (scenario, parameters, estimator, t_i): the dF distribution (median, 2.5/97.5 %, mean, sd), the
    percentile at which dF = 0 (the paper's "indistinguishable") falls, the exact model's dF (the mean of the
    ``exact`` estimator over repeats), and the protocol's resolution (the central 95 % of the null: two
    independent true-idling measurements) with the fraction of repeats inside it. The grid-mean rows
    (t_idle_us = ``GRID_MEAN``) also carry the scorecard's statistic, max over t_i of |dF| per repeat
    (median, 2.5/97.5 %), beside the null's (median, 97.5 %)."""
    null = null_differences(dist)
    scen_max = max_abs(dist[dist.scenario != "true_idle"], "dF_gate_vs_idle", ["scenario", "parameters", "estimator",
                                                                                 "repeat"])
    null_max = max_abs(null, "dF_gate_null", ["estimator", "pair"]) if len(null) else pd.Series(dtype=float)
    rows = []
    for (scenario, params, est, t), d in dist[dist.scenario != "true_idle"].groupby(
            ["scenario", "parameters", "estimator", "t_idle_us"], sort=False):
        x = d.dF_gate_vs_idle.to_numpy()
        exact = dist[(dist.scenario == scenario) & (dist.parameters == params) & (dist.estimator == "exact")
                     & np.isclose(dist.t_idle_us, t)].dF_gate_vs_idle.mean()
        nd = null[(null.estimator == est) & np.isclose(null.t_idle_us, t)].dF_gate_null.to_numpy()
        lo, hi = np.quantile(nd, [0.025, 0.975]) if len(nd) > 1 else (np.nan, np.nan)
        pct = percentile_of(x, 0.0)
        q = np.quantile(x, [0.025, 0.5, 0.975])
        rows.append({"scenario": scenario, "parameters": params, "estimator": est, "t_idle_us": t,
                     "repeats": len(x), "dF_gate_median": q[1], "dF_gate_q025": q[0], "dF_gate_q975": q[2],
                     "dF_gate_mean": x.mean(), "dF_gate_sd": x.std(ddof=1) if len(x) > 1 else np.nan,
                     "dF_gate_exact": exact, "paper_dF_gate": 0.0, "sampling_percentile": pct,
                     "paper_inside_central_95": bool(2.5 <= pct <= 97.5),
                     "null_pairs": len(nd), "null_sd": nd.std(ddof=1) if len(nd) > 1 else np.nan,
                     "null_q025": lo, "null_q975": hi,
                     "fraction_inside_null_95": float(((x >= lo) & (x <= hi)).mean()) if len(nd) > 1 else np.nan})
        if t == GRID_MEAN:
            m = scen_max.loc[(scenario, params, est)].to_numpy()
            nm = null_max.loc[est].to_numpy() if est in null_max.index.get_level_values(0) else np.zeros(0)
            rows[-1].update({"max_abs_dF_median": np.median(m), "max_abs_dF_q025": np.quantile(m, 0.025),
                             "max_abs_dF_q975": np.quantile(m, 0.975),
                             "null_max_abs_median": np.median(nm) if len(nm) else np.nan,
                             "null_max_abs_q975": np.quantile(nm, 0.975) if len(nm) else np.nan})
    return pd.DataFrame(rows)
