"""Superoperators of every calibrated gate of one bias point into the hash-keyed cache; a manifest."""

import time

import pandas as pd

from common import logger, open_system_of
from wahwah.physics.device import TRANSMONS
from wahwah.control.gateset import row_superops
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
system = open_system_of(snakemake, int(snakemake.wildcards.bias))
log.info("ensemble members: %s", {k: len(w) for k, w in system.weights.items()})
gates = pd.read_csv(snakemake.input.gates)
rows = []
for _, r in gates.iterrows():
    start = time.perf_counter()
    g = row_superops(system, r, p.settings["cache_dir"])
    elapsed = time.perf_counter() - start
    for k in TRANSMONS:
        rows.append({**{c: r[c] for c in ("bias_point", "tg_ns", "target", "envelope", "theta", "parameters")},
                     "transmon": k, "members": g.superops[k].shape[0], "key": g.keys[k]})
    log.info("%s %s %s tg=%g %s: keys %s hits %s (%.3f s)", r.target, r.envelope, r.theta, r.tg_ns,
             r.parameters, g.keys, g.hits, elapsed)
write_table(snakemake.output[0], pd.DataFrame(rows), {"settings": p.settings, "numerics": p.numerics})
