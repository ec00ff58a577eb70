"""The tomography stage's scorecard rows with the sampling percentile of the paper's "indistinguishable" (§4)."""

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import with_qpt_sampling

log = logger(snakemake)
frame = with_qpt_sampling(pd.read_csv(snakemake.input.rows), pd.read_csv(snakemake.input.summary), snakemake.params.tg)
write_table(snakemake.output[0], frame)
log.info("\n%s", frame.to_string())
