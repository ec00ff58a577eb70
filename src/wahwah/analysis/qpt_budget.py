"""The QPT budget table (issue 13): fidelities of the exact process per variant, and shortfalls to true idling.

For every (t_g, variant, t_i) the scenario's F_gate, F1, F2 and P_leak (of the sequence-averaged
transfer matrix, as the paper averages its 64 sequences) beside true idling under the same variant:
``shortfall = F_gate(true idling) - F_gate``. Leakage alone costs about P_leak of F_gate: a qubit state
losing a fraction q of |1> to |2> has F1 = 1 - q and F2 >= 1 - q/2 with P_leak = q/2, so
F_gate = (F1 + F2 + 1)/3 drops by P_leak (``leakage_shortfall``); the rest of the shortfall is
phase (dephasing-like) error.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.qpt import exact_transfer_matrix, f1_f2, f_gate, leaked

COLUMNS = ("F_gate", "F1", "F2", "P_leak")


def channel_fidelities(channel_out: np.ndarray) -> list[dict]:
    """F_gate, F1, F2, P_leak per t_i of the sequence-averaged exact process (channel_out (n_seq, n_t, 4, d, d))."""
    r = np.mean([[exact_transfer_matrix(c) for c in per_t] for per_t in channel_out], axis=0)
    out = []
    for x in r:
        f1, f2 = f1_f2(x)
        out.append({"F_gate": f_gate(x), "F1": f1, "F2": f2, "P_leak": leaked(x)})
    return out


def budget_table(channels: list[dict], tg_ns: float) -> pd.DataFrame:
    """Tidy budget rows from ``experiments.qpt_budget.budget_channels``: one per (variant, scenario, t_i)."""
    rows = []
    for c in channels:
        for t, fid, n in zip(c["t_idle_ns"], channel_fidelities(c["channel_out"]), c["qa_pulses"]):
            rows.append({"tg_ns": tg_ns, "scenario": c["scenario"], "parameters": c["parameters"],
                         "t_idle_us": t / 1e3, "variant": c["variant"], **fid, "qa_pulses": n,
                         "n_sequences": c["channel_out"].shape[0]})
    table = pd.DataFrame(rows)
    keys = ["tg_ns", "variant", "t_idle_us"]
    idle = table[table.scenario == "true_idle"].set_index(keys)[list(COLUMNS)].add_suffix("_true_idle")
    table = table.join(idle, on=keys)
    table["shortfall"] = table.F_gate_true_idle - table.F_gate
    table["shortfall_F1"] = table.F1_true_idle - table.F1
    table["shortfall_F2"] = table.F2_true_idle - table.F2
    table["leakage_shortfall"] = table.P_leak - table.P_leak_true_idle
    table["P_leak_per_qa_pulse"] = np.where(table.qa_pulses > 0, table.leakage_shortfall / table.qa_pulses.where(
        table.qa_pulses > 0, 1.0), np.nan)
    return table


# component -> (variant it switches off, how): the full model's shortfall minus that variant's
COMPONENTS = {"coherent (no noise)": "no_noise", "compensation error": "exact_virtual_z",
              "Q_b frequency noise": "no_qb_frequency_noise", "Q_b white dephasing": "no_qb_white_dephasing",
              "Q_b relaxation": "no_qb_relaxation"}


# change -> the variant that changes a part within what the data allow: its shortfall minus the full model's
CHANGES = {"|2b> own flux dispersion": "qb_level2_flux_dispersion", "1/f amplitude, low end": "one_over_f_amplitude_low",
           "1/f amplitude, high end": "one_over_f_amplitude_high"}


def components(table: pd.DataFrame) -> pd.DataFrame:
    """Per (t_g, scenario, parameters, t_i): the full shortfall, the no-noise shortfall (coherent error),
    the leakage share (P_leak rise), for each variant of ``COMPONENTS`` what switching its part off removes,
    and for each of ``CHANGES`` how much the shortfall grows (positive) when its part is changed."""
    keys = ["tg_ns", "scenario", "parameters", "t_idle_us"]
    wide = table[table.scenario != "true_idle"].pivot_table(index=keys, columns="variant", values="shortfall")
    leak = table[(table.scenario != "true_idle") & (table.variant == "full")].set_index(keys).leakage_shortfall
    rows = []
    for key, r in wide.iterrows():
        base = {**dict(zip(keys, key)), "full": r.get("full", np.nan), "leakage (full)": leak.get(key, np.nan)}
        for name, variant in COMPONENTS.items():
            if variant not in r:
                continue
            base[name] = r[variant] if variant == "no_noise" else r["full"] - r[variant]
        for name, variant in CHANGES.items():
            if variant in r:
                base[name] = r[variant] - r["full"]
        rows.append(base)
    return pd.DataFrame(rows)
