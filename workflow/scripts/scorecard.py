"""The scorecard: every stage's rows, and the calibrated model's value beside them where it was evaluated."""

import pandas as pd

from common import logger
from wahwah.io import write_table
from wahwah.report.scorecard import with_calibrated, with_explanations

log = logger(snakemake)
frame = pd.concat([pd.read_csv(f) for f in snakemake.input.parts], ignore_index=True)
if len(snakemake.input.predictions):
    frame = with_calibrated(frame, pd.read_csv(snakemake.input.predictions[0]), snakemake.params.tg_ns)
    log.info("calibrated values on %d rows", frame.calibrated_value.notna().sum())
frame = with_explanations(frame)
log.info("%d rows from %d files, %d explained", len(frame), len(snakemake.input.parts),
         (frame.explanation != "").sum())
write_table(snakemake.output[0], frame)
