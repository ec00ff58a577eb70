"""results/tables/line_sensitivity.csv: training observables and held-out numbers against the line's bandwidth at
the calibrated posterior mean (nothing fitted; wahwah.analysis.line_sensitivity)."""

import json
import time

import pandas as pd

from common import inference_problem_of, logger, resolved_noise
from wahwah.analysis.line_sensitivity import held_out_row, sensitivity_rows
from wahwah.experiments.predictive import reduced_settings
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
p = snakemake.params
problem, raw = inference_problem_of(snakemake)
post = json.loads(open(snakemake.input.posterior).read())
theta = dict(zip(post["parameters"], post["posterior_mean"]))
loo = p.cfg["inference"]["loo"]["predictive"]
cfg = {**p.cfg, "inference": {**p.cfg["inference"], "predictive": {**p.cfg["inference"]["predictive"], **loo}}}
arrays, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(arrays, k, cfg["rb"]["pauli_sets"][0]) for k in ("qa", "qb")}
settings = resolved_noise(snakemake, p.settings)
reduced = reduced_settings(cfg, sequences, False)
bandwidths = cfg["inference"]["model_comparison"]["line_bandwidths_MHz"]
start = time.perf_counter()
rows = sensitivity_rows(problem, theta, bandwidths,
                        lambda r: held_out_row(r, theta, cfg, settings, reduced, settings["cache_dir"]))
for r in rows:
    log.info("line %s MHz: training chi2 %.2f, Q_b phase ratio %.3f, alternating DRAG EPS %.4f", r["bandwidth_MHz"],
             r["chi2_total"], r["phase_ratio_qb"], r["rb_qb_alt_drag_eps"])
log.info("%d bandwidths in %.1f s", len(rows), time.perf_counter() - start)
write_table(snakemake.output[0], pd.DataFrame(rows), {"theta": theta, "bandwidths_MHz": list(bandwidths),
                                                      "predictive": cfg["inference"]["predictive"]})
