"""Robustness figure: P2b against the delta error, and P2b and gate error per perturbation and AWG case."""

import pandas as pd

from common import logger
from wahwah.figures.robustness import figure_frame, plot_robustness
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
data = figure_frame(pd.read_csv(snakemake.input.table), pd.read_csv(snakemake.input.scan))
save(plot_robustness(data, p.max_P2b, p.delta_error_MHz), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
