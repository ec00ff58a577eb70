"""Scorecard rows of the foundation stage."""

import json

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import foundation_scorecard

log = logger(snakemake)
summaries = [json.loads(open(f).read()) for f in snakemake.input.devices]
strobes = {theta: pd.read_csv(f) for theta, f in zip(("pi", "pi/2"), snakemake.input.strobe)}
card = foundation_scorecard(summaries, pd.read_csv(snakemake.input.gates), strobes)
write_table(snakemake.output[0], card)
log.info("%d rows", len(card))
