"""Fit the uncertain couplings to the training data: posterior, its table and the calibrated device file."""

import multiprocessing
import time

import numpy as np
import pandas as pd
import yaml

from common import logger
from wahwah.analysis.inference import chain_from_tables, fit, observable_spread, problem_from_config, summary
from wahwah.config.devicefile import load_device_file
from wahwah.io import atomic_path, write_json, write_table
from wahwah.physics.device import resolve
from wahwah.physics.parameters import with_parameters

log = logger(snakemake)
p = snakemake.params
cfg = p.cfg
raw = load_device_file(p.device, p.overrides)
bias = cfg["stroboscopic"]["bias_point"]
chain = chain_from_tables(resolve(raw, bias), pd.read_csv(snakemake.input.readout), pd.read_csv(snakemake.input.gates),
                          pd.read_csv(snakemake.input.pulses12), cfg["readout"]["tg_ns"], cfg["numerics"])
PROBLEM = problem_from_config(cfg, raw, chain)


def cost(z):
    return PROBLEM.cost(z)


start = time.perf_counter()
with multiprocessing.get_context("fork").Pool(snakemake.threads) as pool:
    result = fit(PROBLEM, cfg["inference"]["fit"], costs=lambda zs: np.array(pool.map(cost, list(zs))), log=log.info)
post = summary(PROBLEM, result)
post["spread"] = observable_spread(PROBLEM, result, cfg["inference"]["predictive"]["draws"] * 2,
                                   cfg["inference"]["fit"]["seed"] + 2)
log.info("fit done in %.1f s; chi2 of the observations %.2f (%d observations)", time.perf_counter() - start,
         post["chi2_observations"], post["n_observations"])
for o in post["observations"]:
    log.info("  %-32s value %.4g +- %.3g: supplement %.4g (%+.2f sd), calibrated %.4g (%+.2f sd)", o["name"], o["value"],
             o["sigma"], o["supplement"], o["pull_supplement"], o["calibrated"], o["pull_calibrated"])
table = pd.DataFrame({"parameter": post["parameters"], "prior_centre": post["prior_centre"],
                      "prior_width": post["prior_width"], "posterior_mean": post["posterior_mean"],
                      "posterior_sd": post["posterior_sd"], "unit": post["unit"],
                      "importance_mean": post["importance"]["mean"], "importance_sd": post["importance"]["sd"]})
meta = {"inference": cfg["inference"], "device": p.device, "importance_ess": post["importance"]["ess"]}
write_table(snakemake.output.table, table, meta)
write_json(snakemake.output.posterior, post)
sample = pd.DataFrame(PROBLEM.centre + PROBLEM.width * result["sample_z"], columns=list(PROBLEM.names))
sample["cost"] = result["sample_cost"]
imp = result["importance"]
draws = pd.DataFrame(imp["theta"], columns=list(PROBLEM.names))
draws["cost"], draws["weight"] = imp["cost"], imp["weights"]
write_table(snakemake.output.samples, pd.concat([sample.assign(stage="global"), draws.assign(stage="importance")],
                                                ignore_index=True), meta)
device = with_parameters(raw, dict(zip(post["parameters"], post["posterior_mean"])))
header = (f"# {raw['name']} with the inference stage's posterior mean (results/tables/inference.csv): "
          + ", ".join(f"{n} = {v:.5g}" for n, v in zip(post["parameters"], post["posterior_mean"]))
          + ".\n# Written by rule inference_fit; used by every stage with `model: calibrated`.\n")
with atomic_path(snakemake.output.device) as tmp:
    tmp.write_text(header + yaml.safe_dump(device, sort_keys=False))
