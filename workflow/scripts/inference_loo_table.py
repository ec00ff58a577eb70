"""The leave-one-group-out / discrepancy table: posteriors, dropped-group chi2, the default's choice, held-out numbers."""

import json

import pandas as pd

from common import logger
from wahwah.analysis.inference_loo import QUANTITIES, loo_table
from wahwah.io import write_table

log = logger(snakemake)
fits = [json.loads(open(f).read()) for f in snakemake.input.fits]
predictive = pd.concat([pd.read_csv(f) for f in snakemake.input.predictive], ignore_index=True)
table = loo_table(fits, predictive)
write_table(snakemake.output[0], table, {"loo": snakemake.params.loo})
for r in table.to_dict("records"):
    log.info("%-16s chi2 fitted %6.2f, dropped %7.2f (%d) | %s", r["variant"], r["chi2_fitted"], r["chi2_dropped"],
             r["n_dropped"], ", ".join(f"{q} {r[q]:.4g} [{r[q + '_ci68_low']:.4g}, {r[q + '_ci68_high']:.4g}]"
                                       for q in QUANTITIES))
