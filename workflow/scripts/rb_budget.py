"""Error budget per step: every RB case at its shortest t_s, with the full model, with decoherence
off (coherent errors: leakage, phases, calibration) and with ideal gates plus decoherence (the limit)."""

import json

import pandas as pd

from common import logger, open_system_of
from wahwah.analysis.rb import fit_case
from wahwah.experiments.rb import KEY_COLUMNS, buffers, compensation, ideal_pairs, pulse_pairs, rb_cases, run_case
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.experiments.virtualz import with_coupling
from wahwah.io import read_arrays, write_table
from wahwah.physics.engine import noiseless

log = logger(snakemake)
p = snakemake.params
rb, s = p.rb, p.settings
tg, pauli = float(p.tg), p.pauli_set
coupling = json.load(open(snakemake.input.coupling))["used"]
system = with_coupling(open_system_of(snakemake, rb["bias_point"]), "qb", "qa", coupling)
coherent = noiseless(system)
table = pd.read_csv(snakemake.input.gates)
raw, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(raw, k, pauli) for k in ("qa", "qb")}
variants = {"full": (system, pulse_pairs(system, table, s["cache_dir"]), True),
            "coherent": (coherent, pulse_pairs(coherent, table, s["cache_dir"]), True),
            "decoherence_limit": (system, None, False)}
rows = []
for case in rb_cases(rb["drag_parameters"], rb["wahwah_parameters"]):
    tb = float(buffers(case.mode, tg, rb)[0])
    for variant, (sys_, pulses, spectators) in variants.items():
        if pulses is None:
            ideal = ideal_pairs(sys_, tg)
            pulses = {d: ideal[d[0]] for d in case.drives}
        _, arrays = run_case(sys_, case, pulses, sequences, tg, tb, 1e3 * rb["span_us"], rb["data_points"],
                             compensation(table, case, spectators) if variant != "decoherence_limit" else {})
        for name, a in arrays.items():
            fit = fit_case(a["n_pi2"], a["fidelity"], rb["bootstrap_resamples"], rb["seed"])
            sel = fit[fit.selected].iloc[0]
            keys = dict(zip(KEY_COLUMNS, name.split("|")))
            rows.append({**keys, "variant": variant, "model": sel.model, "eps": sel.eps, "eps_ci_low": sel.eps_ci_low,
                         "eps_ci_high": sel.eps_ci_high, "P2_target_final": a["P2_target"][:, -1].mean(),
                         "P2_other_final": a["P2_other"][:, -1].mean()})
            log.info("%s %s: %s eps = %.4g", name, variant, sel.model, sel.eps)
write_table(snakemake.output[0], pd.DataFrame(rows), {"rb": rb, "tg_ns": tg, "pauli_set": pauli})
