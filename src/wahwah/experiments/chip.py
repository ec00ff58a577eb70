"""The chip's collision table: every drive's designs (:mod:`wahwah.control.chip`) on every spectator.

One row per (drive, spectator, theta, design): the spectator's 0-1 and 1-2 transitions against
the drive's carrier (delta, speed limit 2 pi / |delta|, inside ``window_MHz`` or not), the
landscape probe's max over phi of its final P2 (four pulses, spectator in (|0> + i|1>)/sqrt2),
its qubit error after one pulse up to a virtual Z (the measure for 0-1 neighbours: an average
gate infidelity against the identity, leakage included, phase-independent), the phase the pulse
induces on it (deg, :func:`wahwah.experiments.observables.induced_phase_rad`) and the drive's own
gate error. The recommended design of a (drive, theta) is the one of least damage to its worst
spectator, max over spectators of max(max_phi P2, qubit error), among those whose own gate error is
within chip.design.max_gate_error (:func:`wahwah.control.chip.recommend`): a pulse that protects a
1-2 neighbour by exciting a 0-1 neighbour is not recommended.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

from wahwah.control.chip import DriveDesigns, design_drive, drives, recommend, spectator_numbers, transitions
from wahwah.control.speed_settings import probe_settings, pulse_settings
from wahwah.experiments.observables import induced_phase_rad
from wahwah.physics.device import Device

COLUMNS = ("drive", "carrier_GHz", "spectator", "theta", "design", "family", "designed_for", "delta_01_MHz",
           "delta_12_MHz", "speed_limit_01_ns", "speed_limit_12_ns", "in_window_01", "in_window_12", "endangered",
           "max_P2", "phase_of_max_rad", "spectator_error", "induced_phase_deg", "gate_error", "recommended")


def settings_of(run: dict) -> dict:
    """Everything the stage takes from a validated run config: chip (tg_ns, collisions, design), the landscape
    probe, pulses, numerics, optimal and the AWG clock."""
    chip = run["chip"]
    return {"tg_ns": float(chip["tg_ns"]), "collisions": chip["collisions"], "design": chip["design"],
            "probe": probe_settings(run["landscape"]), "pulses": pulse_settings(run["pulses"]),
            "numerics": run["numerics"], "optimal": run["optimal"], "rate_GSps": run["pulses"]["sample_rate_GSps"]}


def label(design) -> str:
    """A design's name in the tables: the family, and for a design the spectators it protects."""
    return design.family if not design.designed_for else f"{design.family}[{'+'.join(design.designed_for)}]"


def drive_rows(device: Device, dd: DriveDesigns, window_MHz: float, max_gate_error: float) -> list[dict]:
    """Rows (:data:`COLUMNS`) of every design of one (drive, theta) on every spectator."""
    rows = []
    for design in dd.designs:
        for s, panel in dd.panels.items():
            n = spectator_numbers(panel, design)
            tr = {t["transition"]: t for t in transitions(device, dd.drive, s, window_MHz)}
            rows.append({"drive": dd.drive, "carrier_GHz": device.carrier_GHz(dd.drive), "spectator": s,
                         "theta": dd.theta, "design": label(design), "family": design.family,
                         "designed_for": "+".join(design.designed_for),
                         **{f"{k}_{t}{u}": tr[t][k + u] for t in tr for k, u in (("delta", "_MHz"),
                                                                                 ("speed_limit", "_ns"))},
                         **{f"in_window_{t}": tr[t]["in_window"] for t in tr},
                         "endangered": s in dd.endangered, "max_P2": n["max_P2"],
                         "phase_of_max_rad": n["phase_of_max_rad"], "spectator_error": n["spectator_error"],
                         "induced_phase_deg": float(np.rad2deg(induced_phase_rad(panel.op_b, n["u"], panel.tg_ns))),
                         "gate_error": design.gate_error, "recommended": False})
    scores = {}
    for r in rows:
        scores[r["design"]] = max(scores.get(r["design"], 0.0), r["max_P2"], r["spectator_error"])
    errors = {label(d): d.gate_error for d in dd.designs}
    best = recommend(scores, errors, max_gate_error)
    for r in rows:
        r["recommended"] = r["design"] == best
    return rows


def design_rows(dd: DriveDesigns, rows: list[dict]) -> list[dict]:
    """One row per design of one (drive, theta): its parameters (JSON), gate error, max over every spectator and
    over the endangered ones of max_phi P2, largest spectator qubit error, recommended."""
    out = []
    for design in dd.designs:
        mine = [r for r in rows if r["design"] == label(design)]
        endangered = [r["max_P2"] for r in mine if r["endangered"]]
        out.append({"drive": dd.drive, "theta": dd.theta, "design": label(design), "family": design.family,
                    "designed_for": "+".join(design.designed_for), "endangered": "+".join(dd.endangered),
                    "gate_error": design.gate_error, "max_P2_all": max(r["max_P2"] for r in mine),
                    "max_P2_endangered": max(endangered) if endangered else np.nan,
                    "max_spectator_error": max(r["spectator_error"] for r in mine),
                    "recommended": mine[0]["recommended"], "parameters": json.dumps(design.parameters)})
    return out


def multi_gains(designs: pd.DataFrame) -> pd.DataFrame:
    """Per (drive, theta) with >= 2 endangered spectators: max over every spectator of max_phi P2 of (c) the
    single-spectator Wah-Wah designed for the worst neighbour (the first endangered), (a) the multi-modulation
    Wah-Wah, (b) the optimal pulse; gains c / a and c / b."""
    out = []
    for (drive, theta), g in designs.groupby(["drive", "theta"], sort=False):
        names = g.endangered.iloc[0].split("+") if g.endangered.iloc[0] else []
        if len(names) < 2:
            continue
        value = {d: float(g[g.design == d].max_P2_all.iloc[0]) for d in g.design}
        c = value[f"wahwah[{names[0]}]"]
        a, b = value.get(f"wahwah_multi[{'+'.join(names)}]", np.nan), value.get(f"optimal[{'+'.join(names)}]", np.nan)
        out.append({"drive": drive, "theta": theta, "endangered": "+".join(names), "worst_neighbour": names[0],
                    "max_P2_worst_neighbour_wahwah": c, "max_P2_multi_wahwah": a, "max_P2_optimal": b,
                    "gain_multi_wahwah": c / a, "gain_optimal": c / b})
    return pd.DataFrame(out)


def collision_map(device: Device, settings: dict, only_drives=None, log=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(collision table (:data:`COLUMNS`), designs table) of every drive (or ``only_drives``) and theta of
    chip.collisions.thetas."""
    coll, rows, designs = settings["collisions"], [], []
    for drive in only_drives or drives(device):
        for theta in coll["thetas"]:
            dd = design_drive(device, drive, theta, settings["tg_ns"], settings["pulses"], settings["numerics"],
                              settings["probe"], coll, settings["design"], settings["optimal"], settings["rate_GSps"],
                              log=log)
            mine = drive_rows(device, dd, coll["window_MHz"], settings["design"]["max_gate_error"])
            rows += mine
            designs += design_rows(dd, mine)
    return pd.DataFrame(rows, columns=list(COLUMNS)), pd.DataFrame(designs)
