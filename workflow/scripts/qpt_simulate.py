"""Simulate tomography of idling Q_b at one t_g: true idling and under each kind of Q_a RB pulse train."""

import json
import time

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.control.gateset import select_gate
from wahwah.experiments.qpt import qa_train, qb_pulses, simulate_qpt
from wahwah.experiments.rb_sequences import draw_sequences, n_max_for, seed_for
from wahwah.experiments.virtualz import with_coupling
from wahwah.io import write_arrays

log = logger(snakemake)
p = snakemake.params
qpt, rb, s = p.qpt, p.rb, p.settings
tg = float(snakemake.wildcards.tg)
coupling = json.load(open(snakemake.input.coupling))["used"]
system = with_coupling(open_system_of(snakemake, rb["bias_point"]), "qb", "qa", coupling)
gates = pd.read_csv(snakemake.input.gates)
rows01 = {th: select_gate(gates, tg_ns=tg, target="qb", envelope="drag", theta=th, parameters=rb["drag_parameters"])
          for th in ("pi", "pi/2")}
p12 = pd.read_csv(snakemake.input.pulses12)
rows12 = {th: select_gate(p12, tg_ns=tg, target="qb", theta=th) for th in ("pi", "pi/2")}
pulses = qb_pulses(system, rows01, rows12, s["cache_dir"])
rb_gates = pd.read_csv(snakemake.input.rb_gates)
t_idle = 1e3 * np.asarray(qpt["t_idle_us"])
n_max = n_max_for(t_idle.max() + tg + qpt["tb_ns"], tg, qpt["tb_ns"]) + 1
seqs = draw_sequences("qa", "experiment", n_max, qpt["trains"], qpt["randomisations"],
                      seed_for(qpt["seed"], "qa", "experiment"))
scenarios = [("true_idle", "none", None)] + [("drag_rb", rb["drag_parameters"], ("drag", rb["drag_parameters"]))] + [
    ("wahwah_rb", w, ("wahwah", w)) for w in qpt["wahwah_parameters"]]
arrays = {}
for name, params, kind in scenarios:
    start = time.perf_counter()
    train = None
    if kind is not None:
        rows = rb_gates[(rb_gates.carrier == "qa") & (rb_gates.envelope == kind[0]) & (rb_gates.parameters == kind[1])]
        train = qa_train(system, rows, seqs, qpt["tb_ns"], cache_dir=s["cache_dir"])
    out = simulate_qpt(system, pulses, t_idle, train)
    arrays[f"{name}|{params}#populations"] = out["populations"]
    arrays[f"{name}|{params}#channel_out"] = out["channel_out"]
    log.info("%s (%s): %s sequences, %.1f s", name, params, out["populations"].shape[0], time.perf_counter() - start)
arrays["t_idle_ns"] = t_idle
write_arrays(snakemake.output[0], {"qpt": qpt, "tg_ns": tg, "lambda1_qb_drive_on_qa": coupling}, **arrays)
