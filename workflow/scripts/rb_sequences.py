"""Draw the RB sequences of both transmons for one Pauli set: tidy table and arrays."""

import pandas as pd

from common import logger
from wahwah.experiments.rb_sequences import draw_sequences, n_max_for, seed_for, sequences_frame, to_arrays
from wahwah.io import write_arrays, write_table

log = logger(snakemake)
rb = snakemake.params.rb
pauli = snakemake.wildcards.pauli
n_max = n_max_for(1e3 * rb["span_us"], snakemake.params.shortest_step, 0.0)
frames, arrays = [], {}
for k in ("qa", "qb"):
    seqs = draw_sequences(k, pauli, n_max, rb["trains"], rb["randomisations"], seed_for(rb["seed"], k, pauli))
    frames.append(sequences_frame(seqs))
    arrays.update(to_arrays(seqs))
    log.info("%s %s: %d sequences, N_max = %d", k, pauli, seqs.n_sequences, n_max)
meta = {"rb": rb, "n_max": n_max}
write_table(snakemake.output.table, pd.concat(frames, ignore_index=True), meta)
write_arrays(snakemake.output.arrays, meta, **arrays)
