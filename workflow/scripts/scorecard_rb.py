"""Scorecard rows of the RB stage."""

import json

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import rb_scorecard

log = logger(snakemake)
i, p = snakemake.input, snakemake.params
noise_fit = json.loads(open(i.noise_fit).read())
frame = rb_scorecard(pd.read_csv(i.eps), pd.read_csv(i.extrapolation), p.main_tg, p.pauli_set,
                     noise_fit if p.fitted else None)
write_table(snakemake.output[0], frame)
log.info("\n%s", frame.to_string())
