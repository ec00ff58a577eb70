"""Figure simultaneous_rb: EPS of standard, alternating and simultaneous RB of the chip's pair, and the decays."""

import pandas as pd

from common import logger
from wahwah.figures.simultaneous_rb import eps_frame, plot_simultaneous_rb
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = eps_frame(pd.read_csv(snakemake.input.table))
save(plot_simultaneous_rb(data, pd.read_csv(snakemake.input.decays)), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
