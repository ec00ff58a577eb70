"""estimator_distribution.csv and its summary: every repeat's fits, and per case the distribution's summary."""

import pandas as pd

from common import logger
from wahwah.analysis.protocol import summarise
from wahwah.io import write_table

log = logger(snakemake)
dist = pd.concat([pd.read_csv(f) for f in snakemake.input.repeats], ignore_index=True)
summary = summarise(dist, ["device_model", "case", "pauli_set", "shots", "target", "mode", "target_envelope",
                           "target_parameters", "other_envelope", "other_parameters", "tg_ns", "ts_ns"])
meta = {"protocol": snakemake.params.protocol, "repeats": snakemake.params.repeats}
write_table(snakemake.output.distribution, dist, meta)
write_table(snakemake.output.summary, summary, meta)
log.info("\n%s", summary[["device_model", "case", "pauli_set", "shots", "model", "eps_median", "eps_q025",
                          "eps_q975", "eps_exact", "paper_eps", "sampling_percentile", "coverage"]].to_string())
