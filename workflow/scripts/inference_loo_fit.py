"""One variant of the leave-one-group-out / discrepancy study: its posterior and training-side numbers (JSON).

One core per variant: Snakemake runs the variants side by side. Reads training inputs only."""

import json
import time

import numpy as np

from common import inference_problem_of, logger
from wahwah.analysis.inference_loo import fit_variant
from wahwah.io import write_json

log = logger(snakemake)
p = snakemake.params
cfg, variant = p.cfg, snakemake.wildcards.variant
problem, _ = inference_problem_of(snakemake)
post = json.loads(open(snakemake.input.posterior).read())
warm = np.array(min(post["fits"], key=lambda f: f["cost"])["z"])
start = time.perf_counter()
out = fit_variant(problem, variant, cfg["inference"]["fit"], cfg["inference"]["loo"]["discrepancy"]["prior_sd_log"],
                  warm, log=log.info, reference=post)
log.info("%s: mean %s, sd %s; chi2 fitted %.2f (%d), dropped %.2f (%d), training cost %.3f; %.1f s", variant,
         np.round(out["mean"], 4).tolist(), np.round(out["sd"], 4).tolist(), out["chi2_fitted"], out["n_fitted"], out["chi2_dropped"], out["n_dropped"],
         out["training_cost"], time.perf_counter() - start)
for g, v in out["inflation"].items():
    log.info("  inflation %-9s s = %.3f (log s %.3f +- %.3f)", g, v["s"], v["log_s"], v["log_s_sd"])
write_json(snakemake.output[0], out)
