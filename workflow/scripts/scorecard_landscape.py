"""Scorecard rows of the landscape stage: Table S3's Wah-Wah optima against simulation."""

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import landscape_rows

log = logger(snakemake)
card = landscape_rows(pd.read_csv(snakemake.input.optima))
write_table(snakemake.output[0], card)
log.info("%d rows", len(card))
