"""The bound: one chunk of delta values (rule bound_chunk), or the chunks joined (bound_table)."""

import time

import pandas as pd

from common import logger
from wahwah.control.bound import bound
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params

if snakemake.rule == "bound_chunk":
    device = load_device(p.device, p.settings["bias_point"], p.overrides)
    log.info("chunk %s: delta = %s MHz", snakemake.wildcards.chunk, p.deltas_MHz)
    start = time.perf_counter()
    rows = bound(device, p.deltas_MHz, p.settings, p.pulses, p.numerics, p.probe, p.optimal, p.rate_GSps,
                 log=log.info)
    seconds = time.perf_counter() - start
    log.info("%d rows in %.1f s", len(rows), seconds)
    write_table(snakemake.output[0], pd.DataFrame(rows),
                {"chunk": snakemake.wildcards.chunk, "deltas_MHz": p.deltas_MHz, "settings": p.settings,
                 "optimal": p.optimal, "rate_GSps": p.rate_GSps, "pulses": p.pulses, "numerics": p.numerics,
                 "probe": p.probe, "device": p.device, "overrides": p.overrides})
else:
    frame = pd.concat([pd.read_csv(f) for f in snakemake.input.chunks], ignore_index=True)
    frame = frame.sort_values(["theta", "delta_MHz", "threshold", "family"], ascending=[True, True, False, True],
                              ignore_index=True)
    log.info("%d rows from %d chunks", len(frame), len(snakemake.input.chunks))
    write_table(snakemake.output[0], frame,
                {"settings": p.settings, "optimal": p.optimal,
                 "note": "tg_min_ns: shortest t_g of the grid with max_phi P2b and gate error <= threshold (NaN: "
                         "none); DRAG full scan, Wah-Wah and optimal bisected; optimal as played (ZOH)"})
