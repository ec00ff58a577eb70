"""rb_leakage_rates.csv: the exact quantities of every RB case beside each fit model's estimates."""

import pandas as pd

from common import logger
from wahwah.analysis.leakage_rates import leakage_table
from wahwah.io import write_table

log = logger(snakemake)
cat = lambda files: pd.concat([pd.read_csv(f) for f in files], ignore_index=True)  # noqa: E731
table = leakage_table(cat(snakemake.input.exact), cat(snakemake.input.fits))
write_table(snakemake.output.table, table, {"rb": snakemake.params.rb})
write_table(snakemake.output.decays, cat(snakemake.input.decays), {"rb": snakemake.params.rb})
log.info("%d rows", len(table))
