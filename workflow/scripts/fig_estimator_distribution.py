"""Render estimator_distribution(_full): histograms of the fitted EPS over repeats, with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import protocol
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
data = protocol.frame(pd.read_csv(snakemake.input.distribution), snakemake.params.shots)
save(protocol.plot(data), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows plotted", len(data))
