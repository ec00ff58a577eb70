"""Scorecard rows of the decoherence stage."""

import json

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import decoherence_scorecard

log = logger(snakemake)
i = snakemake.input
frame = decoherence_scorecard(pd.read_csv(i.t2), pd.read_csv(i.table), json.loads(open(i.coupling).read()))
write_table(snakemake.output[0], frame)
log.info("\n%s", frame.to_string())
