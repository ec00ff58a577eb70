"""Render figure model_comparison (issue 20 §2), with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import model_comparison
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
data = model_comparison.comparison_frame(pd.read_csv(i.table))
save(model_comparison.plot_comparison(data), o.pdf, o.png)
write_table(o.csv, data)
log.info("model_comparison: %d rows", len(data))
