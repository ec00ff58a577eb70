"""Fit every RB decay of one t_g and Pauli set with the paper's models and their SPAM-free forms."""

import time

import pandas as pd

from common import logger
from wahwah.analysis.rb import fit_case, leakage_rates
from wahwah.experiments.rb import KEY_COLUMNS
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
rb = snakemake.params.rb
arrays, meta = read_arrays(snakemake.input.arrays)
names = sorted({k.split("#")[0] for k in arrays})
frames = []
start = time.perf_counter()
for i, name in enumerate(names):
    n, f = arrays[f"{name}#n_pi2"], arrays[f"{name}#fidelity"]
    fits = fit_case(n, f, rb["bootstrap_resamples"], rb["seed"] + i)
    key = dict(zip(KEY_COLUMNS, name.split("|")))
    rates = {f"target_{k}": v for k, v in leakage_rates(n, arrays[f"{name}#P2_target"].mean(axis=0)).items()}
    rates.update({f"other_{k}": v for k, v in leakage_rates(n, arrays[f"{name}#P2_other"].mean(axis=0)).items()})
    for col, value in key.items():
        fits.insert(list(key).index(col), col, value)
    frames.append(fits.assign(**rates))
    sel = fits[fits.selected].iloc[0]
    elapsed = time.perf_counter() - start
    log.info("[%d/%d] %s: %s eps=%.4g [%.4g, %.4g] A=%.3g (%.0f s, about %.0f s left)", i + 1, len(names), name,
             sel.model, sel.eps, sel.eps_ci_low, sel.eps_ci_high, sel.A, elapsed, elapsed / (i + 1) * (len(names) - i - 1))
out = pd.concat(frames, ignore_index=True)
for col in ("tg_ns", "tb_ns", "ts_ns"):
    out[col] = out[col].astype(float)
write_table(snakemake.output[0], out, {"rb": rb, "simulation": meta.get("parameters", {})})
