"""Robustness of every family's operating point and the cost of the AWG (results/tables/robustness.csv)."""

import pandas as pd

from common import logger
from wahwah.experiments.robustness import robustness
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, p.settings["bias_point"], p.overrides)
tables = {name: pd.read_csv(path) for name, path in snakemake.input.items() if name not in ("device", "code")}
rows, scan = robustness(device, tables, p.settings, p.gate_times_ns, p.pulses, p.numerics, p.probe, p.decoherence,
                        log=log.info)
write_table(snakemake.output.table, rows, {"settings": p.settings, "probe": p.probe})
write_table(snakemake.output.scan, scan, {"settings": p.settings})
log.info("%d rows, %d scan points", len(rows), len(scan))
