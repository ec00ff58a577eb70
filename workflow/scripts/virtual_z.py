"""Virtual-Z calibration: induced phases per pulse, the coupling scan, and the coupling used (derived or the inference's)."""

import json

import pandas as pd

from common import logger, open_system_of
from wahwah.io import write_json, write_table
from wahwah.control.gateset import optimised_gates
from wahwah.experiments.virtualz import VirtualZRun

log = logger(snakemake)
p = snakemake.params
s = p.settings
system = open_system_of(snakemake)
gates = pd.read_csv(snakemake.input.gates)
keys = dict(tg_ns=float(s["tg_ns"]), parameters=s["pulse_parameters"])
vz = {**s["virtual_z"], "pulse_parameters": s["pulse_parameters"]}
optimised = None
if s["virtual_z"]["optima_table"]:
    optimised = optimised_gates(pd.read_csv(snakemake.input.optima[0]), s["bias_point"], s["tg_ns"],
                                p.pulses["sigma_over_tg"], p.pulses["edge_offset"])
    log.info("optimised Wah-Wah pulses: %s", sorted(optimised))
fitted = None
if snakemake.input.posterior:
    post = json.loads(open(snakemake.input.posterior[0]).read())
    fitted = post["posterior_mean"][post["parameters"].index("lambda1_qb_drive_on_qa")]
table, traces, scan, coupling = VirtualZRun(system, gates, keys, vz, s["cache_dir"]).run(optimised, fitted)
log.info("\n%s\ncoupling %s", table.to_string(), coupling)
meta = {"settings": s}
write_table(snakemake.output.table, table, meta)
write_table(snakemake.output.traces, traces, meta)
write_table(snakemake.output.scan, scan, meta)
write_json(snakemake.output.coupling, coupling)
