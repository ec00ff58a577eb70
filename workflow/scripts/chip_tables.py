"""The chip's collision and designs tables of every drive, and the multi-spectator gains."""

import pandas as pd

from common import logger
from wahwah.experiments.chip import multi_gains
from wahwah.io import write_table

log = logger(snakemake)
table = pd.concat([pd.read_csv(f) for f in snakemake.input.tables], ignore_index=True)
designs = pd.concat([pd.read_csv(f, keep_default_na=False, na_values=[""]) for f in snakemake.input.designs],
                    ignore_index=True)
designs["endangered"] = designs["endangered"].fillna("")
gains = multi_gains(designs)
write_table(snakemake.output.table, table)
write_table(snakemake.output.designs, designs)
write_table(snakemake.output.gains, gains)
for _, g in gains.iterrows():
    log.info("drive %s, theta %s: worst-neighbour Wah-Wah %.2e, multi %.2e (gain %.3g), optimal %.2e (gain %.3g)",
             g.drive, g.theta, g.max_P2_worst_neighbour_wahwah, g.max_P2_multi_wahwah, g.gain_multi_wahwah,
             g.max_P2_optimal, g.gain_optimal)
