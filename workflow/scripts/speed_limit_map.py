"""Speed-limit map: one chunk of delta values (rule speed_map_chunk), or the chunks joined (speed_map_table)."""

import time

import pandas as pd

from common import logger
from wahwah.control.speed_map import shortest, speed_map, table
from wahwah.io import write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p = snakemake.params

if snakemake.rule == "speed_map_chunk":
    device = load_device(p.device, p.settings["bias_point"], p.overrides)
    log.info("chunk %s: delta = %s MHz", snakemake.wildcards.chunk, p.deltas_MHz)
    start = time.perf_counter()
    rows = table(speed_map(device, p.deltas_MHz, p.settings, p.pulses, p.numerics, p.probe, log=log.info))
    seconds = time.perf_counter() - start
    log.info("%d rows in %.1f s", len(rows), seconds)
    write_table(snakemake.output[0], pd.DataFrame(rows),
                {"chunk": snakemake.wildcards.chunk, "deltas_MHz": p.deltas_MHz, "settings": p.settings,
                 "pulses": p.pulses, "numerics": p.numerics, "probe": p.probe, "device": p.device,
                 "overrides": p.overrides})
else:
    frame = pd.concat([pd.read_csv(f) for f in snakemake.input.chunks], ignore_index=True)
    frame = frame.sort_values(["theta", "delta_MHz", "envelope", "tg_ns"], ignore_index=True)
    for r in shortest(frame.to_dict("records")):
        log.info("theta %s, delta %+7.1f MHz, %-6s: shortest t_g %s ns", r["theta"], r["delta_MHz"], r["envelope"],
                 r["shortest_tg_ns"])
    log.info("%d rows from %d chunks", len(frame), len(snakemake.input.chunks))
    write_table(snakemake.output[0], frame,
                {"settings": p.settings, "bias_point_deltas_MHz": p.bias_deltas,
                 "note": "DRAG rows: every t_g of the grid; Wah-Wah rows: the t_g the search visited "
                         "(search 'bisect' assumes that Wah-Wah, once it meets, meets at every longer t_g)"})
