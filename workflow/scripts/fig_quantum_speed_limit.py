"""Quantum speed-limit figure: shortest t_g of DRAG, Wah-Wah and optimal control against delta."""

import pandas as pd

from common import logger
from wahwah.figures.quantum_speed_limit import limit_frame, plot_quantum_speed_limit
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = limit_frame(pd.read_csv(snakemake.input.table))
save(plot_quantum_speed_limit(data, snakemake.params.tg_max_ns), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
