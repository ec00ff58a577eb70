"""Simulate every RB case at one t_g and Pauli set, over its t_b scan: decays and per-sequence arrays."""

import time

import numpy as np
import pandas as pd

from common import logger, rb_system_of
from wahwah.experiments.rb import buffers, compensation, pulse_pairs, rb_cases, run_case
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_arrays, write_table

log = logger(snakemake)
p = snakemake.params
rb, s = p.rb, p.settings
tg, pauli = float(snakemake.wildcards.tg), snakemake.wildcards.pauli
system, coupling = rb_system_of(snakemake)
table = pd.read_csv(snakemake.input.gates)
raw, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(raw, k, pauli) for k in ("qa", "qb")}
pulses = pulse_pairs(system, table, s["cache_dir"])
rows, arrays = [], {}
cases = rb_cases(rb["drag_parameters"], rb["wahwah_parameters"])
start = time.perf_counter()
for i, case in enumerate(cases, 1):
    for tb in buffers(case.mode, tg, rb):
        r, a = run_case(system, case, pulses, sequences, tg, float(tb), 1e3 * rb["span_us"], rb["data_points"],
                        compensation(table, case, rb["virtual_z"]))
        rows += r
        arrays.update(a)
    elapsed = time.perf_counter() - start
    log.info("[%d/%d] %s %s done, %.1f s, about %.0f s left", i, len(cases), case.mode, case.drives, elapsed,
             elapsed / i * (len(cases) - i))
meta = {"rb": rb, "tg_ns": tg, "pauli_set": pauli, "lambda1_qb_drive_on_qa": coupling}
write_table(snakemake.output.decays, pd.DataFrame(rows), meta)
flat = {f"{name}#{k}": np.asarray(v) for name, d in arrays.items() for k, v in d.items()}
write_arrays(snakemake.output.arrays, meta, **flat)
