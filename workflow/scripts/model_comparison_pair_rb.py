"""Held-out RB of one model on the coupled pair (issue 20 §2): its posterior mean with its J (engine ``pair``)
and with J = 0 (``pair_J0``), the pair engine at the Markovian noise, the product model's gate set.

The LOO stage's reduced experiments (``inference.loo.predictive``: standard t_b points, data points), but all
of the RB stage's sequences: the pair's cost is its gate superoperators, not the sequences, and J's shift of
the alternating-DRAG EPS is smaller than the spread between subsets of the sequences."""

import json
import time

import pandas as pd

from common import logger, resolved_noise
from wahwah.analysis.pair_rb import pair_rb_rows, pair_rb_values
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.pair_rb import member_pair_decays
from wahwah.experiments.predictive import reduced_settings
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
p = snakemake.params
arrays, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(arrays, k, p.cfg["rb"]["pauli_sets"][0]) for k in ("qa", "qb")}
loo = {**p.cfg["inference"]["loo"]["predictive"], "rb_sequences": sequences["qb"].n_sequences}
cfg = {**p.cfg, "inference": {**p.cfg["inference"], "predictive": {**p.cfg["inference"]["predictive"], **loo}}}
raw = load_device_file(p.device, p.overrides)
post = json.loads(open(snakemake.input.fit).read())
settings = resolved_noise(snakemake, p.settings)
reduced = reduced_settings(cfg, sequences, False)
theta = dict(zip(post["parameters"], post["mean"]))
rows, memo, j_model = [], {}, None
for engine in ("pair", "pair_J0"):
    start = time.process_time()
    th = theta if engine == "pair" else {**theta, "bus_coupling_MHz": 0.0}
    if engine == "pair_J0" and j_model == 0.0:  # the model has no J: its own run is the J = 0 one
        rows += [{**r, "engine": engine} for r in rows]
        break
    decays, j = member_pair_decays(raw, th, cfg, settings, reduced, memo)
    j_model = j if engine == "pair" else j_model
    values = pair_rb_values(decays, cfg["rb"]["extrapolation_points"])
    cpu = time.process_time() - start
    rows += pair_rb_rows(post["variant"], engine, j, values)
    log.info("%s %s (J/2pi = %.3f MHz): %s; %.1f s CPU", post["variant"], engine, j,
             ", ".join(f"{q} {v:.4g}" for q, v in values.items()), cpu)
write_table(snakemake.output[0], pd.DataFrame(rows),
            {"predictive": cfg["inference"]["predictive"], "member": "posterior_mean", "noise": "Markovian part"})
