"""Speed-limit map figure: shortest t_g of DRAG and optimised Wah-Wah against delta."""

import pandas as pd

from common import logger
from wahwah.figures.speed_limit_map import map_frame, plot_speed_limit_map
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
data = map_frame(pd.read_csv(snakemake.input.table), {int(b): d for b, d in p.bias_deltas.items()},
                 p.operating_tg_ns)
save(plot_speed_limit_map(data, p.thresholds), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, data)
log.info("%d rows", len(data))
