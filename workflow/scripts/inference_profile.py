"""The likelihood profile along one fitted parameter (the others re-fitted at each value)."""

import json
import time

import numpy as np
import pandas as pd

from common import logger
from wahwah.analysis.inference import chain_from_tables, problem_from_config, profile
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
best = min(post["fits"], key=lambda f: f["cost"])
s = cfg["inference"]["profile"]
i = problem.names.index(s["parameter"])
mean, sd = post["posterior_mean"][i], post["posterior_sd"][i]
start = time.perf_counter()
points = profile(problem, np.array(best["z"]), s["parameter"], s["span"], s["points"], s["max_nfev"], sd, log=log.info)
log.info("profile done in %.1f s", time.perf_counter() - start)
rows = [{"parameter": s["parameter"], "value": pt["value"], "cost": pt["cost"],
         "delta_cost": pt["cost"] - best["cost"], "laplace_delta_cost": 0.5 * ((pt["value"] - mean) / sd) ** 2,
         **{f"profiled_{n}": problem.centre[j] + problem.width[j] * pt["z"][j] for j, n in enumerate(problem.names)
            if j != i}}
        for pt in points]
write_table(snakemake.output[0], pd.DataFrame(rows), {"profile": s, "best_cost": best["cost"]})
