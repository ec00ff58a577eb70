"""Simulated Ramsey and echo of both transmons, fitted (Table S2)."""

import pandas as pd

from common import logger, open_system_of
from wahwah.analysis.coherence import run_coherence
from wahwah.physics.device import TRANSMONS
from wahwah.control.gateset import row_superops, select_gate
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
s = p.settings
system = open_system_of(snakemake)
gates = pd.read_csv(snakemake.input.gates)
traces, results = [], []
for k in TRANSMONS:
    keys = dict(tg_ns=float(s["tg_ns"]), target=k, envelope="drag", parameters=s["coherence"]["pulse_parameters"])
    half = row_superops(system, select_gate(gates, theta="pi/2", **keys), s["cache_dir"])
    full = row_superops(system, select_gate(gates, theta="pi", **keys), s["cache_dir"])
    frame, result = run_coherence(system, k, half, full, s["coherence"])
    log.info("%s", result)
    traces.append(frame)
    results.append(result)
meta = {"settings": s, "noise": {k: system.noise[k].as_dict() for k in TRANSMONS},
        "members": {k: len(system.weights[k]) for k in TRANSMONS}}
write_table(snakemake.output.traces, pd.concat(traces, ignore_index=True), meta)
write_table(snakemake.output.t2, pd.DataFrame(results), meta)
