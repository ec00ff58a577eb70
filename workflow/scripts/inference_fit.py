"""Fit the uncertain couplings to the training data: posterior, its table and the calibrated device file."""

import time

import pandas as pd

from common import logger
from wahwah.analysis.calibrate import calibrated_device_text, fit_posterior, posterior_table, samples_table
from wahwah.analysis.inference import chain_from_tables, problem_from_config
from wahwah.config.devicefile import load_device_file
from wahwah.io import atomic_path, write_json, write_table
from wahwah.physics.device import resolve

log = logger(snakemake)
p = snakemake.params
cfg = p.cfg
raw = load_device_file(p.device, p.overrides)
bias = cfg["stroboscopic"]["bias_point"]
chain = chain_from_tables(resolve(raw, bias), pd.read_csv(snakemake.input.readout), pd.read_csv(snakemake.input.gates),
                          pd.read_csv(snakemake.input.pulses12), cfg["readout"]["tg_ns"], cfg["numerics"])
problem = problem_from_config(cfg, raw, chain)
start = time.perf_counter()
result, post = fit_posterior(problem, cfg["inference"], snakemake.threads, log=log.info)
log.info("fit done in %.1f s; chi2 of the observations %.2f (%d observations)", time.perf_counter() - start,
         post["chi2_observations"], post["n_observations"])
for o in post["observations"]:
    log.info("  %-32s value %.4g +- %.3g: supplement %.4g (%+.2f sd), calibrated %.4g (%+.2f sd)", o["name"], o["value"],
             o["sigma"], o["supplement"], o["pull_supplement"], o["calibrated"], o["pull_calibrated"])
meta = {"inference": cfg["inference"], "device": p.device, "importance_ess": post["importance"]["ess"]}
write_table(snakemake.output.table, posterior_table(post), meta)
write_json(snakemake.output.posterior, post)
write_table(snakemake.output.samples, samples_table(problem, result), meta)
with atomic_path(snakemake.output.device) as tmp:
    tmp.write_text(calibrated_device_text(raw, post, "results/tables/inference.csv",
                                          "Written by rule inference_fit; used by every stage with `model: calibrated`."))
