"""Scorecard rows of the RB stage."""

import json

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import rb_scorecard, with_sampling

log = logger(snakemake)
i, p = snakemake.input, snakemake.params
noise_fit = json.loads(open(i.noise_fit).read())
frame = rb_scorecard(pd.read_csv(i.eps), pd.read_csv(i.extrapolation), p.main_tg, p.pauli_set,
                     noise_fit if p.fitted else None)
if hasattr(i, "sampling"):  # the paper's protocol repeated (issue 19): its percentile beside the ratio rule
    frame = with_sampling(frame, pd.read_csv(i.sampling), p.main_tg)
write_table(snakemake.output[0], frame)
log.info("\n%s", frame.to_string())
