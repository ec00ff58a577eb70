"""The RB pulses and the Fig. 2 / S2 trains without the rotating-wave approximation against their RWA propagators
(results/tables/beyond_rwa.csv)."""

import time

import pandas as pd

from common import logger
from wahwah.experiments.beyond_rwa import compare_pulses, compare_trains, sequence_bounds
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, p.settings["bias_point"], p.overrides)
start = time.perf_counter()
gates = pd.read_csv(snakemake.input.gates)
table = compare_pulses(device, gates, p.settings, log=log.info)
table = pd.concat([table, compare_trains(device, gates, p.settings, log=log.info), sequence_bounds(table, p.settings)],
                  ignore_index=True)
log.info("%d rows in %.1f s", len(table), time.perf_counter() - start)
write_table(snakemake.output.table, table, {"settings": p.settings, "device": p.device, "overrides": p.overrides,
                                            "note": "full: mean over the carrier phases; step_change and "
                                                    "truncation_change: the difference's change at check_dt_ps "
                                                    "and check_levels"})
