"""Fit every RB decay of one t_g and Pauli set with the paper's models and their SPAM-free forms."""

import time

import numpy as np
import pandas as pd

from common import logger
from wahwah.analysis.rb import fit_cases, leakage_rates_many
from wahwah.experiments.rb import KEY_COLUMNS
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
rb = snakemake.params.rb
arrays, meta = read_arrays(snakemake.input.arrays)
names = sorted({k.split("#")[0] for k in arrays})
start = time.perf_counter()
# every case in one batch (their resamples too): each case's fit is what it gets alone
fits = fit_cases([(arrays[f"{name}#n_pi2"], arrays[f"{name}#fidelity"]) for name in names], rb["bootstrap_resamples"],
                 [rb["seed"] + i for i in range(len(names))])
rates = {}
for who in ("target", "other"):
    for size in {arrays[f"{name}#n_pi2"].size for name in names}:
        group = [name for name in names if arrays[f"{name}#n_pi2"].size == size]
        found = leakage_rates_many(np.stack([arrays[f"{name}#n_pi2"] for name in group]),
                                   np.stack([arrays[f"{name}#P2_{who}"].mean(axis=0) for name in group]))
        for name, r in zip(group, found):
            rates.setdefault(name, {}).update({f"{who}_{k}": v for k, v in r.items()})
frames = []
for name, fit in zip(names, fits):
    key = dict(zip(KEY_COLUMNS, name.split("|")))
    for col, value in key.items():
        fit.insert(list(key).index(col), col, value)
    frames.append(fit.assign(**rates[name]))
    sel = fit[fit.selected].iloc[0]
    log.info("%s: %s eps=%.4g [%.4g, %.4g] A=%.3g", name, sel.model, sel.eps, sel.eps_ci_low, sel.eps_ci_high, sel.A)
log.info("%d cases fitted in %.1f s", len(names), time.perf_counter() - start)
out = pd.concat(frames, ignore_index=True)
for col in ("tg_ns", "tb_ns", "ts_ns"):
    out[col] = out[col].astype(float)
write_table(snakemake.output[0], out, {"rb": rb, "simulation": meta.get("parameters", {})})
