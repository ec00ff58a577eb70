"""The simulated Wah-Wah optimum of one landscape panel, beside Table S3's parameters (the design procedure of
:func:`wahwah.control.design.design`, on the landscape rule's grid)."""

import pandas as pd

from common import logger
from wahwah.control.design import design
from wahwah.io import read_arrays, write_table
from wahwah.physics.device import load_device

log = logger(snakemake)
p, wc = snakemake.params, snakemake.wildcards
device = load_device(p.device, int(wc.bias), p.overrides)
grid, _ = read_arrays(snakemake.input.landscape)
Am, fm = grid.pop("Am"), grid.pop("fm_MHz")
d = design(device, float(wc.tg), p.theta, p.pulses, p.numerics, p.landscape, grid=(Am, fm, grid), log=log.info)
log.info("optimum: %s", d.row)
write_table(snakemake.output[0], pd.DataFrame([d.row]), {**d.keys, "landscape": p.landscape})
