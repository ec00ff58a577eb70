"""Concatenate the per-t_g tomography tables into results/tables/qpt.csv and results/qpt/ptm.csv."""

import pandas as pd

from common import logger
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
table = pd.concat([pd.read_csv(f) for f in i.tables], ignore_index=True)
write_table(o.table, table)
write_table(o.ptm, pd.concat([pd.read_csv(f) for f in i.ptm], ignore_index=True))
log.info("%d rows", len(table))
