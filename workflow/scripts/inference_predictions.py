"""Predictions of both models beside the paper (train and held out), and the sensitivity of the headline numbers."""

import json

import pandas as pd

from common import logger
from wahwah.analysis.predictions import held_out_values, predictions_table, sensitivity_table
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
pred, rb = p.inference["predictive"], p.rb
tg = float(pred["tg_ns"])
post = json.loads(open(snakemake.input.posterior).read())
predictive = pd.concat([pd.read_csv(f) for f in snakemake.input.predictive], ignore_index=True)
eps = pd.read_csv(snakemake.input.rb_eps)
eps = eps[(eps.tg_ns == tg) & (eps.pauli_set == rb["pauli_sets"][0])]
qpt = pd.read_csv(snakemake.input.qpt)
qpt = qpt[(qpt.tg_ns == tg) & (qpt.estimator == "exact")
          & ((qpt.scenario == "true_idle") | ((qpt.scenario == "drag_rb") & (qpt.parameters == rb["drag_parameters"]))
             | ((qpt.scenario == "wahwah_rb") & (qpt.parameters == "paper")))]
stage = held_out_values(eps, qpt, rb["extrapolation_points"])
table = predictions_table(post, predictive, stage)
meta = {"inference": p.inference, "tg_ns": tg}
write_table(snakemake.output.predictions, table, meta)
write_table(snakemake.output.sensitivity, sensitivity_table(post, predictive), meta)
for r in table.itertuples():
    log.info("%-9s %-30s paper %.4g +- %.3g | supplement %.4g | calibrated %.4g [%.4g, %.4g]", r.role, r.quantity,
             r.paper_value, r.paper_uncertainty, r.supplement_value, r.calibrated_value, r.calibrated_ci68_low,
             r.calibrated_ci68_high)
