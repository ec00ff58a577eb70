"""The tune-up sequence (0-1 and 1-2) of both transmons, calibrated and mis-set, in voltages."""

import time

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.experiments.readout import TRANSITIONS, model_from_table, pulse_specs, tuneup
from wahwah.io import write_table
from wahwah.physics.device import TRANSMONS

log = logger(snakemake)
p, i = snakemake.params, snakemake.input
ro = p.readout
system = open_system_of(snakemake, p.bias_point)
gates, pulses12, table = pd.read_csv(i.gates), pd.read_csv(i.pulses12), pd.read_csv(i.table)
frames = []
for n, k in enumerate(TRANSMONS):
    specs = pulse_specs(gates, pulses12, k, ro["tg_ns"])
    model = model_from_table(table, k, "beta_true")
    for m, transition in enumerate(TRANSITIONS):
        start = time.perf_counter()
        rng = np.random.default_rng([ro["seed"], n, 1 + m])  # per transmon and transition
        frames.append(tuneup(system, k, specs, transition, model, ro["shots"], rng, ro["tuneup_fraction"],
                             ro["buffer_ns"], p.settings["cache_dir"]))
        log.info("%s %s tune-up: %.1f s", k, transition, time.perf_counter() - start)
write_table(snakemake.output[0], pd.concat(frames, ignore_index=True),
            {"readout": ro, "bias_point": p.bias_point, "numerics": p.numerics})
