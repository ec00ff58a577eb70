"""The posterior's shape along one parameter: a finer profile than the stage's, and free fits from its other valleys."""

import json
import time

import numpy as np
import pandas as pd

from common import inference_problem_of, logger
from wahwah.analysis.inference import local_fit, profile
from wahwah.analysis.inference_loo import profile_valleys
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
cfg = p.cfg
problem, _ = inference_problem_of(snakemake)
post = json.loads(open(snakemake.input.posterior).read())
best = min(post["fits"], key=lambda f: f["cost"])
s = cfg["inference"]["loo"]["profile"]
name = s["parameter"]
i = problem.names.index(name)
start = time.perf_counter()
points = profile(problem, np.array(best["z"]), name, s["span"], s["points"], s["max_nfev"], log=log.info)
rows = [{"kind": "profile", "parameter": name, "value": pt["value"], "cost": pt["cost"],
         "delta_cost": pt["cost"] - best["cost"],
         **{f"z_{n}": pt["z"][j] for j, n in enumerate(problem.names)}} for pt in points]
for v in profile_valleys([pt["value"] for pt in points], [pt["cost"] for pt in points]):
    z0 = next(pt["z"] for pt in points if pt["value"] == v)
    f = local_fit(problem, z0, s["max_nfev"] * 3)
    log.info("free fit from the valley at %s = %.4g: cost %.3f -> %s = %.4g", name, v, f["cost"], name,
             problem.centre[i] + problem.width[i] * f["z"][i])
    rows.append({"kind": "free_fit_from_valley", "parameter": name, "start_value": v,
                 "value": problem.centre[i] + problem.width[i] * f["z"][i], "cost": f["cost"],
                 "delta_cost": f["cost"] - best["cost"], **{f"z_{n}": f["z"][j] for j, n in enumerate(problem.names)}})
log.info("profile done in %.1f s", time.perf_counter() - start)
write_table(snakemake.output[0], pd.DataFrame(rows), {"profile": s, "best_cost": best["cost"]})
