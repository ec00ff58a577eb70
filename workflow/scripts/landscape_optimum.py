"""The simulated Wah-Wah optimum of one landscape panel, beside Table S3's parameters."""

import pandas as pd

from common import logger
from wahwah.physics.device import load_device
from wahwah.io import read_arrays, write_table
from wahwah.control.landscape import make_panel
from wahwah.control.optima import optimum_row
from wahwah.config.runconfig import table_key

log = logger(snakemake)
p, wc = snakemake.params, snakemake.wildcards
device = load_device(p.device, int(wc.bias), p.overrides)
panel = make_panel(device, float(wc.tg), p.theta, p.pulses, p.numerics, p.landscape)
grid, _ = read_arrays(snakemake.input.landscape)
Am, fm = grid.pop("Am"), grid.pop("fm_MHz")
table = {table_key(r): r for r in p.pulses["table"]}
paper = table.get((int(wc.bias), float(wc.tg), "qa", "wahwah", p.theta))
keys = {"bias_point": int(wc.bias), "tg_ns": float(wc.tg), "theta": p.theta}
row = optimum_row(panel, keys, Am, fm, grid, paper, p.landscape["optimiser_starts"],
                  p.landscape["optimiser_max_evals"], log=log.info)
log.info("optimum: %s", row)
write_table(snakemake.output[0], pd.DataFrame([row]), {**keys, "landscape": p.landscape})
