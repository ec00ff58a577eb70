"""Render Fig. 2 or S2 from the stroboscopic populations."""

import pandas as pd

from common import logger
from wahwah.figures.strobe import plot
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = pd.read_csv(snakemake.input.data)
save(plot(data, snakemake.params.theta, snakemake.params.phase_step_deg),
     snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows plotted", len(data))
