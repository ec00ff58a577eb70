"""Render the figures of the decoherence stage (coherence, virtual_z, idle_model) and their CSVs."""

import json

import pandas as pd

from common import logger
from wahwah.figures import coherence, idle_model, virtual_z
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
name = snakemake.wildcards.fig
if name == "coherence":
    data = pd.read_csv(i.traces)
    fig = coherence.plot(data, pd.read_csv(i.t2))
elif name == "virtual_z":
    data = pd.read_csv(i.traces)
    fig = virtual_z.plot(data, pd.read_csv(i.table), pd.read_csv(i.scan), json.loads(open(i.coupling).read()))
else:
    data = pd.read_csv(i.data)
    fig = idle_model.plot(data)
save(fig, o.pdf, o.png)
write_table(o.csv, data)
log.info("%s: %d rows plotted", name, len(data))
