"""qpt_distribution.csv and its summary: every repeat's F_gate and its difference to true idling, and per
scenario, estimator and t_i the distribution's summary beside the paper's "indistinguishable"."""

import pandas as pd

from common import logger
from wahwah.analysis.qpt_distribution import GRID_MEAN, summarise, with_differences
from wahwah.io import write_table

log = logger(snakemake)
dist = with_differences(pd.concat([pd.read_csv(f) for f in snakemake.input.repeats], ignore_index=True))
first = ["scenario", "parameters", "repeat", "estimator", "t_idle_us", "F_gate", "dF_gate_vs_idle"]
dist = dist[first + [c for c in dist.columns if c not in first]]
summary = summarise(dist)
meta = {"distribution": snakemake.params.distribution, "grid_mean_t_idle_us": GRID_MEAN,
        "grid_mean": "rows with t_idle_us = -1 average each column over the idle grid (t_i > 0)"}
write_table(snakemake.output.distribution, dist, meta)
write_table(snakemake.output.summary, summary, meta)
log.info("\n%s", summary[summary.t_idle_us == GRID_MEAN].to_string())
