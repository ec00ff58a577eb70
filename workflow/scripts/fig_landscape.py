"""Fig. S3 for every (bias point, t_g): image plots of max_phi P2b, and their data (one CSV) (rule figS3);
or figure figS3_measured_procedure: the simulated maps beside those by the measured maps' procedure."""

import pandas as pd

from common import logger
from wahwah.figures.style import save
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
if snakemake.rule == "figS3_measured_procedure":
    from wahwah.figures.landscape_procedure import plot_procedure, procedure_frame, summary

    p = snakemake.params
    frames = []
    for theta, sim_path, proc_path in zip(p.thetas, snakemake.input.landscapes, snakemake.input.measured):
        simulated, sim_meta = read_arrays(sim_path)
        measured, _ = read_arrays(proc_path)
        n_phases = {"panel": sim_meta["parameters"]["landscape"]["n_phases"], "procedure": p.procedure["n_phases"]}
        frames.append(procedure_frame({**p.panel, "theta": theta}, simulated, measured, n_phases))
    data = pd.concat(frames, ignore_index=True)
    save(plot_procedure(data, p.table), snakemake.output.pdf, snakemake.output.png)
    for _, row in summary(data, p.table).iterrows():
        log.info("theta %s: %s", row.theta, {k: float(f"{v:.4g}") if isinstance(v, float) else v for k, v in row.items()})
    write_table(snakemake.output.csv, data, {**p.panel, "procedure": p.procedure})
else:
    import json
    from pathlib import Path

    from wahwah.figures.landscape import panel_frame, plot_figS3

    deltas = {}  # bias point -> delta / 2 pi (MHz), from the device summaries
    for path in snakemake.input.get("devices", []):
        summary = json.loads(Path(path).read_text())
        deltas[int(summary["bias_point"])] = summary["delta_MHz"]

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
        letters = ("b", "d") if Path(png).stem == "figS3" else None  # the paper's simulated panels
        save(plot_figS3(sel, opt, delta_MHz=deltas.get(int(bias)), letters=letters), pdf, png)
        log.info("%s: %d points", pdf, len(sel))
    write_table(snakemake.output.csv, data)
