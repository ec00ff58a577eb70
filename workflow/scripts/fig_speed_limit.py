"""DRAG and optimised Wah-Wah leakage against gate time for each bias point."""

import json

import pandas as pd

from common import logger
from wahwah.figures.landscape import plot_speed_limit, speed_limit_frame
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
deltas = {}
for path in snakemake.input.devices:
    summary = json.loads(open(path).read())
    deltas[int(summary["bias_point"])] = summary["delta_MHz"]
data = speed_limit_frame(pd.read_csv(snakemake.input.optima), deltas)
save(plot_speed_limit(data, deltas), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
