"""Scorecard rows of the tomography stage."""

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import qpt_scorecard

log = logger(snakemake)
frame = qpt_scorecard(pd.read_csv(snakemake.input.table))
write_table(snakemake.output[0], frame)
log.info("\n%s", frame.to_string())
