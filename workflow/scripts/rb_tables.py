"""RB tables: all decays, the EPS of every case, t_s and model, and the linear extrapolations to t_s = 0."""

import pandas as pd

from common import logger
from wahwah.analysis.rb_tables import extrapolations
from wahwah.io import write_table

log = logger(snakemake)
rb = snakemake.params.rb
cat = lambda files: pd.concat([pd.read_csv(f) for f in files], ignore_index=True)  # noqa: E731
decays, eps = cat(snakemake.input.decays), cat(snakemake.input.fits)
extrapolation = extrapolations(eps[eps.selected], rb["extrapolation_points"])
log.info("extrapolations:\n%s", extrapolation.to_string())
meta = {"rb": rb}
write_table(snakemake.output.decays, decays, meta)
write_table(snakemake.output.eps, eps, meta)
write_table(snakemake.output.extrapolation, extrapolation, meta)
write_table(snakemake.output.gates, cat(snakemake.input.gates), meta)
write_table(snakemake.output.points, cat(snakemake.input.points), meta)
