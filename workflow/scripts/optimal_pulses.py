"""Optimal Q_a pulses at the beyond stage's bias point, every t_g and theta (results/tables/optimal_pulses.csv and
their samples, results/waveforms/optimal_bias<b>.csv)."""

import time

import pandas as pd

from common import logger
from wahwah.experiments.robustness import optimal_pulses
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, p.bias_point, p.overrides)
tables = {"gates": pd.read_csv(snakemake.input.gates), "optima": pd.read_csv(snakemake.input.optima)}
start = time.perf_counter()
rows, waves = optimal_pulses(device, tables, p.bias_point, p.gate_times_ns, p.thetas, p.optimal, p.pulses, p.numerics,
                             p.probe, log=log.info)
log.info("%d pulses in %.1f s", len(rows), time.perf_counter() - start)
meta = {"optimal": p.optimal, "pulses": p.pulses, "numerics": p.numerics, "probe": p.probe, "device": p.device,
        "note": "max_P2b, gate_error and peak_MHz computed from the samples of the waveforms file, held (ZOH)"}
write_table(snakemake.output.table, rows, meta)
write_table(snakemake.output.waveforms, waves, meta)
