"""Render fig4, figS5, qpt_ptm or qpt_budget from the tomography tables, with the plotted data as CSV."""

from pathlib import Path

import pandas as pd

from common import logger
from wahwah.figures import qpt
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
name = Path(o.png).stem
if name == "qpt_budget":
    data = pd.read_csv(i.budget)
    fig = qpt.plot_budget(data)
elif name == "qpt_ptm":
    data = qpt.ptm_frame(pd.read_csv(i.ptm), 1e3 * snakemake.params.heatmap_t_idle_us)
    fig = qpt.plot_ptm(data)
else:
    data = pd.read_csv(i.table)
    fig = qpt.plot_fidelities(data, ["F_gate"] if name == "fig4" else ["F1", "F2"])
save(fig, o.pdf, o.png)
write_table(o.csv, data)
log.info("%s: %d rows", name, len(data))
