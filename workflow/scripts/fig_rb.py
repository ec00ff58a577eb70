"""Render fig3, figS4, rb_decays, rb_budget or rb_noise from the RB tables, with the plotted data as CSV."""

import json

import pandas as pd

from common import logger
from wahwah.figures import rb
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o, p = snakemake.input, snakemake.output, snakemake.params
eps, extrapolation = pd.read_csv(i.eps), pd.read_csv(i.extrapolation)
if snakemake.wildcards.fig == "rb_noise":
    data = pd.read_csv(i.noise)
    fig = rb.plot_noise(data, json.loads(open(i.noise_fit).read()))
elif snakemake.wildcards.fig == "rb_budget":
    data = pd.read_csv(i.budget)
    fig = rb.plot_budget(data)
elif snakemake.wildcards.fig == "rb_decays":
    data = rb.decay_frame(pd.read_csv(i.decays), p.gate_times[0], p.pauli_sets[0])
    fig = rb.plot_decays(data, eps)
else:
    data = pd.concat([rb.series_frame(eps, tg) for tg in p.gate_times], ignore_index=True)
    fig = rb.plot_eps(eps, extrapolation, p.gate_times, p.pauli_sets)
save(fig, o.pdf, o.png)
write_table(o.csv, data)
log.info("%d rows plotted", len(data))
