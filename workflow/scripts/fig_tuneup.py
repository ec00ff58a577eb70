"""Render figure ``tuneup`` from the tune-up table, with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import tuneup
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = tuneup.plot_frame(pd.read_csv(snakemake.input.data))
fig = tuneup.plot(data)
save(fig, snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows plotted", len(data))
