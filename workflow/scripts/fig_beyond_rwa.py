"""Render figure beyond_rwa (issue 20 §2), with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import beyond_rwa
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
data = beyond_rwa.rwa_frame(pd.read_csv(i.table))
save(beyond_rwa.plot_rwa(data), o.pdf, o.png)
write_table(o.csv, data)
log.info("beyond_rwa: %d rows", len(data))
