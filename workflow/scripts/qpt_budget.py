"""QPT error budget (issue 13): the exact Q_b process under every variant, true idling and each Q_a RB scenario."""

import json
import time

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.analysis.qpt_budget import budget_table, components
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.qpt import qa_sequences, scenarios
from wahwah.experiments.qpt_budget import budget_channels, level2_dispersion_of, spectator_phases
from wahwah.experiments.virtualz import with_coupling
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
qpt, rb, s, budget = p.qpt, p.rb, p.settings, p.qpt["budget"]
coupling = json.load(open(snakemake.input.coupling))["used"]
system = with_coupling(open_system_of(snakemake, rb["bias_point"]), "qb", "qa", coupling)
t_idle = 1e3 * np.asarray(budget["t_idle_us"])
kappa = budget["level2_flux_dispersion"]
kappa = level2_dispersion_of(load_device_file(p.device, p.overrides)) if kappa == "device" else float(kappa)
tables = []
for tg, path in zip(budget["gate_times_ns"], snakemake.input.rb_gates):
    start = time.perf_counter()
    rb_gates = pd.read_csv(path)
    # the tomography stage's sequences (same seed and length), so `full` is its exact estimator
    seqs = qa_sequences(qpt, float(tg), 1e3 * max(max(qpt["t_idle_us"]), max(budget["t_idle_us"])))
    cases = scenarios(rb_gates, rb["drag_parameters"], qpt["wahwah_parameters"])
    qa_rows = pd.concat([r for r in cases.values() if r is not None])
    log.info("t_g = %g ns: induced Q_b phases (rad per pulse), calibrated and exact:\n%s", tg,
             spectator_phases(system, qa_rows, s["cache_dir"]).to_string())
    channels = budget_channels(system, cases, seqs, t_idle, float(tg), qpt["tb_ns"], budget["variants"],
                               s["t_max_us"], s["quadrature_tol"], s["cache_dir"], log.info, kappa)
    tables.append(budget_table(channels, float(tg)))
    log.info("t_g = %g ns: %.1f s; components of the shortfall:\n%s", tg, time.perf_counter() - start,
             components(tables[-1]).to_string())
write_table(snakemake.output[0], pd.concat(tables, ignore_index=True),
            {"qpt_budget": budget, "qpt": qpt, "estimator": "exact process (no readout)", "level2_flux_dispersion": kappa,
             "lambda1_qb_drive_on_qa": coupling})
