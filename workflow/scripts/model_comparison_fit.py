"""One model of the comparison (issue 20 §2): the supplement's, the calibrated, or a variant with one device
extension, fitted with the couplings on the training data. Reads training inputs only."""

import json
import time

import numpy as np

from common import inference_problem_of, logger
from wahwah.analysis.model_comparison import CALIBRATED, SUPPLEMENT, fit_model, leakage_check, supplement_fit
from wahwah.io import write_json

log = logger(snakemake)
cfg, model = snakemake.params.cfg, snakemake.wildcards.model
problem, _ = inference_problem_of(snakemake)
post = json.loads(open(snakemake.input.posterior).read())
warm = np.array(min(post["fits"], key=lambda f: f["cost"])["z"])
start = time.perf_counter()
if model == SUPPLEMENT:
    out = supplement_fit(problem)
else:
    variant = None if model == CALIBRATED else next(
        v for v in cfg["inference"]["model_comparison"]["variants"] if v["name"] == model)
    out = fit_model(problem, variant, cfg["inference"]["fit"], warm, post, log=log.info)
log.info("%s: %s = %s +- %s; chi2 %.2f (%d observations), log evidence %.2f; %.1f s", model, out["parameters"],
         np.round(out["mean"], 4).tolist(), np.round(out["sd"], 4).tolist(), out["chi2_fitted"], out["n_fitted"],
         out["log_evidence"], time.perf_counter() - start)
out["leakage_check"] = leakage_check(problem, out)  # after the fit: a property of the fitted model
log.info("Q_b leakage per Q_a DRAG pulse (pair, product): %s", out["leakage_check"])
write_json(snakemake.output[0], out)
