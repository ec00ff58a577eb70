"""Standard, alternating and simultaneous RB of the chip's pair on the open-system engine: EPS and decays."""

import time

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.analysis.rb import fit_case
from wahwah.experiments.rb_sequences import draw_sequences, n_max_for, seed_for
from wahwah.experiments.simultaneous import compensation_of, family_gates, family_pulses, protocols
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
rb, chip, sim = p.rb, p.chip, p.chip["simultaneous"]
tg, pair = float(chip["tg_ns"]), tuple(sim["pair"])
buffers = {"standard": sim["tb_ns"], "alternating": sim["alternating_tb_ns"] or tg + 4.0, "simultaneous": sim["tb_ns"]}
system = open_system_of(snakemake, chip["bias_point"])
table = pd.read_csv(snakemake.input.pulses)
gate_table = pd.read_csv(snakemake.input.gates)
span = 1e3 * rb["span_us"]
pauli = rb["pauli_sets"][0]
n_max = n_max_for(span, tg, min(buffers.values()))
sequences = {k: draw_sequences(k, pauli, n_max, rb["trains"], rb["randomisations"], seed_for(rb["seed"], k, pauli))
             for k in pair}
rows, decays = [], []
for family in sim["families"]:
    start = time.perf_counter()
    gates = family_gates(system, pair, family_pulses(table, pair, family), sim["phase_points"],
                         p.settings["cache_dir"])
    built = time.perf_counter() - start
    data = protocols(system, sequences, gates, pair, tg, buffers, span, rb["data_points"],
                     compensation_of(table, pair, family, rb["virtual_z"], gate_table))
    log.info("%s: superoperators %.1f s, RB %.1f s", family, built, time.perf_counter() - start - built)
    for (protocol, k), (ts, n, f) in data.items():
        key = {"family": family, "protocol": protocol, "transmon": k, "other": pair[1 - pair.index(k)], "tg_ns": tg,
               "tb_ns": buffers[protocol], "t_s_ns": ts, "pauli_set": pauli, "n_sequences": f.shape[0]}
        fit = fit_case(n, f, rb["bootstrap_resamples"], rb["seed"])
        sel = fit[fit.selected].iloc[0]
        rows.append({**key, "model": sel.model, "eps": sel.eps, "eps_ci_low": sel.eps_ci_low,
                     "eps_ci_high": sel.eps_ci_high, "A": sel.A})
        log.info("%s %s %s: t_s = %g ns, EPS = %.4g [%.4g, %.4g] (%s)", family, protocol, k, ts, sel.eps,
                 sel.eps_ci_low, sel.eps_ci_high, sel.model)
        for j, nj in enumerate(n):
            decays.append({**key, "n_pi2": int(nj), "fidelity_mean": f[:, j].mean(),
                           "fidelity_sem": f[:, j].std(ddof=1) / np.sqrt(len(f)) if len(f) > 1 else 0.0})
meta = {"rb": rb, "chip": chip, "noise": {k: v.as_dict() for k, v in system.noise.items()}}
write_table(snakemake.output.table, pd.DataFrame(rows), meta)
write_table(snakemake.output.decays, pd.DataFrame(decays), meta)
