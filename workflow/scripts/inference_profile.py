"""The likelihood profile along one fitted parameter (the others re-fitted at each value)."""

import json
import time

import pandas as pd

from common import logger
from wahwah.analysis.calibrate import profile_table
from wahwah.analysis.inference import chain_from_tables, problem_from_config
from wahwah.config.devicefile import load_device_file
from wahwah.io import write_table
from wahwah.physics.device import resolve

log = logger(snakemake)
p = snakemake.params
cfg = p.cfg
raw = load_device_file(p.device, p.overrides)
chain = chain_from_tables(resolve(raw, cfg["stroboscopic"]["bias_point"]), pd.read_csv(snakemake.input.readout),
                          pd.read_csv(snakemake.input.gates), pd.read_csv(snakemake.input.pulses12),
                          cfg["readout"]["tg_ns"], cfg["numerics"])
problem = problem_from_config(cfg, raw, chain)
post = json.loads(open(snakemake.input.posterior).read())
s = cfg["inference"]["profile"]
start = time.perf_counter()
table = profile_table(problem, post, s, log=log.info)
log.info("profile done in %.1f s", time.perf_counter() - start)
best = min(post["fits"], key=lambda f: f["cost"])
write_table(snakemake.output[0], table, {"profile": s, "best_cost": best["cost"]})
