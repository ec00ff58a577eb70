"""Render the scorecard (results/tables/scorecard.csv) as the HTML report's first page."""

import html

import pandas as pd

from common import logger
from wahwah.io import atomic_path
from wahwah.report.html import judge, scorecard_html

log = logger(snakemake)
p = snakemake.params
frame = pd.read_csv(snakemake.input.table)
intro = ("<p>Vesterinen, Saira, Bruno and DiCarlo, <i>Mitigating information leakage in a crowded spectrum of "
         "weakly anharmonic qubits</i>: every number the paper quotes beside the value this run simulated "
         "(<code>results/tables/scorecard.csv</code>, rows in the order of the stages that add them). "
         f"Config files: {html.escape(', '.join(map(str, p.configfiles)))}.</p>")
page = scorecard_html(frame, title="Reproduction scorecard", ratio_tolerance=p.ratio_tolerance,
                      zero_tolerance=dict(p.zero_tolerance), intro=intro)
with atomic_path(snakemake.output[0]) as tmp:
    tmp.write_text(page, encoding="utf-8")
counts = judge(frame, p.ratio_tolerance, dict(p.zero_tolerance)).status.value_counts().to_dict()
log.info("%d rows: %s", len(frame), counts)
