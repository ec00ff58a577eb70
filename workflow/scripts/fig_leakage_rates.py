"""Render rb_leakage_rates: fitted against exact EPS and asymptote per RB case, with the plotted data as CSV."""

import pandas as pd

from common import logger
from wahwah.figures import leakage_rates
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o, p = snakemake.input, snakemake.output, snakemake.params
data = leakage_rates.frame(pd.read_csv(i.table), p.tg, p.pauli_set)
save(leakage_rates.plot(data), o.pdf, o.png)
write_table(o.csv, data)
log.info("%d rows plotted", len(data))
