"""Render Fig. 1 from the device model and the calibrated pi/2 pulses."""

import json

import pandas as pd

from common import logger
from wahwah.figures.fig1 import envelope_table, level_table, plot
from wahwah.figures.style import save
from wahwah.control.gateset import gate_from_row, select_gate
from wahwah.io import write_table

log = logger(snakemake)
summary = json.loads(open(snakemake.input.device).read())
gates = pd.read_csv(snakemake.input.gates)
pulses = {env: gate_from_row(select_gate(gates, tg_ns=float(snakemake.params.tg_ns), target="qa",
                                          envelope=env, theta="pi/2",
                                          parameters=snakemake.params.parameters))
          for env in ("drag", "wahwah")}
envelopes = envelope_table(pulses)
save(plot(summary, envelopes), snakemake.output.pdf, snakemake.output.png)
write_table(snakemake.output.csv, pd.concat([level_table(summary), envelopes], ignore_index=True))
log.info("fig1 written")
