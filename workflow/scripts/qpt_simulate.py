"""Simulate tomography of idling Q_b at one t_g: true idling and under each kind of Q_a RB pulse train."""

import json
import time

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.experiments.qpt import qa_sequences, qa_train, scenarios, simulate_qpt
from wahwah.experiments.readout import pulse_specs, superops_of
from wahwah.experiments.virtualz import with_coupling
from wahwah.io import write_arrays

log = logger(snakemake)
p = snakemake.params
qpt, rb, s = p.qpt, p.rb, p.settings
tg = float(snakemake.wildcards.tg)
coupling = json.load(open(snakemake.input.coupling))["used"]
system = with_coupling(open_system_of(snakemake, rb["bias_point"]), "qb", "qa", coupling)
gates = pd.read_csv(snakemake.input.gates)
specs = pulse_specs(gates, pd.read_csv(snakemake.input.pulses12), "qb", tg, rb["drag_parameters"])
pulses = superops_of(system, "qb", specs, s["cache_dir"])
rb_gates = pd.read_csv(snakemake.input.rb_gates)
t_idle = 1e3 * np.asarray(qpt["t_idle_us"])
seqs = qa_sequences(qpt, tg, t_idle.max())
arrays = {}
for (name, params), rows in scenarios(rb_gates, rb["drag_parameters"], qpt["wahwah_parameters"]).items():
    start = time.perf_counter()
    train = None if rows is None else qa_train(system, rows, seqs, qpt["tb_ns"], cache_dir=s["cache_dir"])
    out = simulate_qpt(system, pulses, t_idle, train)
    arrays[f"{name}|{params}#populations"] = out["populations"]
    arrays[f"{name}|{params}#channel_out"] = out["channel_out"]
    log.info("%s (%s): %s sequences, %.1f s", name, params, out["populations"].shape[0], time.perf_counter() - start)
arrays["t_idle_ns"] = t_idle
write_arrays(snakemake.output[0], {"qpt": qpt, "tg_ns": tg, "lambda1_qb_drive_on_qa": coupling}, **arrays)
