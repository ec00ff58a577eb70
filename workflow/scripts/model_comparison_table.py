"""The model comparison table: each model's fit, evidence and held-out predictions (issue 20 §2)."""

import json

import pandas as pd

from common import logger
from wahwah.analysis.inference_loo import QUANTITIES
from wahwah.analysis.model_comparison import comparison_table
from wahwah.analysis.pair_rb import join_pair_columns
from wahwah.io import write_table

log = logger(snakemake)
fits = [json.loads(open(f).read()) for f in snakemake.input.fits]
predictive = pd.concat([pd.read_csv(f) for f in snakemake.input.predictive], ignore_index=True)
pair = pd.concat([pd.read_csv(f) for f in snakemake.input.pair_rb], ignore_index=True)
table = join_pair_columns(comparison_table(fits, predictive), pair)  # RB on the coupled pair: new columns pair_*
write_table(snakemake.output[0], table, {"model_comparison": snakemake.params.settings})
for r in table.to_dict("records"):
    log.info("%-11s chi2 %6.2f (%d), log Z %7.2f, BIC %7.2f | %s", r["model"], r["chi2"], r["n_obs"],
             r["log_evidence_laplace"], r["bic"], ", ".join(
                 f"{q} {r[q]:.4g} [{r[q + '_ci68_low']:.4g}, {r[q + '_ci68_high']:.4g}]" for q in QUANTITIES))
