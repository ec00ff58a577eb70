"""Scorecard rows of the decoherence stage: Table S2 T2s and the virtual-Z phases."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .io import scorecard_rows
from .scorecard import row

NAMES = {"qa": "Qa", "qb": "Qb"}
PULSES = {("qb", "qa", "wahwah"): "Qb phase per Qa Wah-Wah", ("qa", "qb", "drag"): "Qa phase per Qb DRAG"}


def decoherence_scorecard(t2: pd.DataFrame, vz: pd.DataFrame, coupling: dict) -> pd.DataFrame:
    """T2 Ramsey/echo of each transmon; |phase| per pulse (paper quotes magnitudes)."""
    rows = []
    for _, r in t2.iterrows():
        for exp, label in (("ramsey", "Ramsey"), ("echo", "echo")):
            rows.append(row(f"T2 {label} {NAMES[r.transmon]}", r[f"T2_{exp}_table_us"], r[f"T2_{exp}_us"],
                            "us", "Table S2"))
    for _, r in vz.iterrows():
        name = PULSES.get((r.spectator, r.driven, r.envelope))
        if name is None or np.isnan(r.paper_deg_per_pulse):
            continue
        suffix = "" if r.parameters == "paper" else f" ({r.parameters} parameters)"
        rows.append(row(f"{name} {r.theta} pulse{suffix}", r.paper_deg_per_pulse, abs(r.phase_deg_per_pulse),
                        "deg", "main text, virtual z calibration"))
    rows.append(row("omega01b-drive coupling lambda1 to Qa reproducing 9.3 deg per pi (fitted)", np.nan,
                    coupling["fitted"], "1", "main text (fit); Table S-couplings gives no value"))
    return scorecard_rows(rows)
