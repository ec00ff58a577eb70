"""Fig. S3 for every (bias point, t_g): image plots of max_phi P2b, and their data (one CSV)."""

import pandas as pd

from common import logger
from wahwah.figures.landscape import panel_frame, plot_figS3
from wahwah.figures.style import save
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
frames = []
for (bias, tg, theta), path in zip(snakemake.params.panels, snakemake.input.landscapes):
    arrays, _ = read_arrays(path)
    frames.append(panel_frame({"bias_point": bias, "tg_ns": float(tg), "theta": theta}, arrays))
data = pd.concat(frames, ignore_index=True)
optima = pd.read_csv(snakemake.input.optima)
outputs = {(int(b), float(t)): (pdf, png) for (b, t), pdf, png in
           zip(snakemake.params.figures, snakemake.output.pdf, snakemake.output.png)}
for (bias, tg), sel in data.groupby(["bias_point", "tg_ns"]):
    pdf, png = outputs[(int(bias), float(tg))]
    opt = optima[(optima.bias_point == bias) & (optima.tg_ns == tg)]
    save(plot_figS3(sel, opt), pdf, png)
    log.info("%s: %d points", pdf, len(sel))
write_table(snakemake.output.csv, data)
