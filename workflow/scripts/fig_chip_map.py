"""Figure chip_map: the chip's frequency plan with its collisions, and the leakage matrices per family."""

import pandas as pd

from common import logger
from wahwah.figures.chip_map import map_frame, plot_chip_map
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
data = map_frame(pd.read_csv(snakemake.input.table), p.theta)
save(plot_chip_map(data, p.endangered_P2), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
