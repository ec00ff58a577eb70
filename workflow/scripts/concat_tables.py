"""Concatenate tidy CSV tables with the same columns."""

import pandas as pd

from common import logger
from wahwah.io import write_table

log = logger(snakemake)
frame = pd.concat([pd.read_csv(f) for f in snakemake.input], ignore_index=True)
log.info("%d rows from %d files", len(frame), len(snakemake.input))
write_table(snakemake.output[0], frame)
