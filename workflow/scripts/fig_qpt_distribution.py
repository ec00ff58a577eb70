"""Render qpt_distribution: F_gate(Q_a RB) - F_gate(true idle) over repeats of the QPT protocol, data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import qpt_distribution
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = qpt_distribution.frame(pd.read_csv(snakemake.input.distribution), pd.read_csv(snakemake.input.summary))
save(qpt_distribution.plot(data), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows plotted", len(data))
