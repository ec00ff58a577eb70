"""Render the inference, predictions or sensitivity figure, with the plotted data as CSV."""

from pathlib import Path

import pandas as pd

from common import logger
from wahwah.figures import inference
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
name = Path(o.png).stem
if name == "inference":
    data = inference.posterior_frame(pd.read_csv(i.table), pd.read_csv(i.samples), pd.read_csv(i.profile))
    fig = inference.plot_posteriors(data)
elif name == "predictions":
    data = inference.predictions_frame(pd.read_csv(i.predictions))
    fig = inference.plot_predictions(data)
else:
    data = pd.read_csv(i.sensitivity)
    fig = inference.plot_sensitivity(data)
save(fig, o.pdf, o.png)
write_table(o.csv, data)
log.info("%s: %d rows", name, len(data))
