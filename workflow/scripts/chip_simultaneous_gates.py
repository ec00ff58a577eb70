"""The pair's pulses calibrated on the chip device, and their errors and leakage alone and both at once."""

import time

import pandas as pd

from common import logger
from wahwah.experiments.simultaneous import family_pulses, joint_pulse_rows, pair_pulse_table, simultaneous_gate_rows
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params
chip, sim, cfg = p.chip, p.chip["simultaneous"], p.cfg
levels, dt = cfg["numerics"]["levels"], cfg["numerics"]["dt_ns"]
device = load_device(chip["device"], chip["bias_point"])
pair = tuple(sim["pair"])
start = time.perf_counter()
pulses = pair_pulse_table(device, pair, cfg, float(chip["tg_ns"]), levels, dt)
log.info("calibrated (%.1f s):\n%s", time.perf_counter() - start, pulses.to_string())
if "joint" in sim["families"]:
    joint = joint_pulse_rows(device, pair, family_pulses(pulses, pair, "drag"), float(chip["tg_ns"]), sim["joint"],
                             levels, dt)
    pulses = pd.concat([pulses, pd.DataFrame(joint)], ignore_index=True)
    log.info("jointly optimised (%.1f s):\n%s", time.perf_counter() - start, pd.DataFrame(joint).to_string())
rows = []
for family in sim["families"]:
    rows += simultaneous_gate_rows(device, pair, family_pulses(pulses, pair, family), family, levels, dt,
                                   sim["relative_phases"])
gates = pd.DataFrame(rows).assign(tg_ns=float(chip["tg_ns"]), levels=levels, dt_ns=dt)
log.info("gates (%.1f s):\n%s", time.perf_counter() - start, gates.to_string())
meta = {"chip": chip, "numerics": cfg["numerics"]}
write_table(snakemake.output.pulses, pulses, meta)
write_table(snakemake.output.gates, gates, meta)
