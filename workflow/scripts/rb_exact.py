"""Exact RB quantities of every case at one t_g and Pauli set (issue 19, §1): leakage, seepage, decay
eigenvalues, asymptote and the exact expected decay, from the RB stage's cached superoperators."""

import time

import pandas as pd

from common import logger, rb_system_of
from wahwah.analysis.leakage_rates import exact_cases
from wahwah.experiments.rb import pulse_pairs, rb_cases
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
rb, s = p.rb, p.settings
tg, pauli = float(snakemake.wildcards.tg), snakemake.wildcards.pauli
system, coupling = rb_system_of(snakemake)
table = pd.read_csv(snakemake.input.gates)
start = time.perf_counter()
pulses = pulse_pairs(system, table, s["cache_dir"])
log.info("superoperators: %.1f s (cache hits: %s)", time.perf_counter() - start,
         all(all(g.hits.values()) for pair in pulses.values() for g in (pair.pi, pair.half)))
rows, decays = exact_cases(system, pulses, table, rb_cases(rb["drag_parameters"], rb["wahwah_parameters"]), tg,
                           pauli, rb, log=log.info)
log.info("%d exact rows in %.1f s", len(rows), time.perf_counter() - start)
meta = {"rb": rb, "tg_ns": tg, "pauli_set": pauli, "lambda1_qb_drive_on_qa": coupling}
write_table(snakemake.output.exact, pd.DataFrame(rows), meta)
write_table(snakemake.output.decays, pd.DataFrame(decays), meta)
