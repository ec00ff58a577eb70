"""Render figure inference_loo (leave one group out, discrepancy, profile), with the plotted data as CSV."""

import json

import pandas as pd

from common import logger
from wahwah.analysis.predictions import HELD_OUT
from wahwah.figures import inference_loo
from wahwah.figures.style import save
from wahwah.io import write_table

log = logger(snakemake)
i, o = snakemake.input, snakemake.output
post = json.loads(open(i.posterior).read())
data = inference_loo.loo_frame(pd.read_csv(i.table), pd.read_csv(i.profile), post,
                               {q: h.paper for q, h in HELD_OUT.items()})
save(inference_loo.plot_loo(data), o.pdf, o.png)
write_table(o.csv, data)
log.info("inference_loo: %d rows", len(data))
