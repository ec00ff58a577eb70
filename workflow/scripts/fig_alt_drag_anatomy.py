"""Render alt_drag_anatomy: the parts of Q_b's alternating-DRAG error, with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import anatomy
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
table, curves = pd.read_csv(i.table), pd.read_csv(i.curves)
save(anatomy.plot(table, curves), o.pdf, o.png)
data = anatomy.frame(table, curves)
write_table(o.csv, data)
log.info("%d rows plotted", len(data))
