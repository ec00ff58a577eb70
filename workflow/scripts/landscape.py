"""One Fig. S3 landscape panel (rule landscape): max_phi P2b over (A_m, f_m) at one bias point, t_g and theta;
or (rule landscape_measured) that panel by the experiment's procedure for the measured maps."""

import time

from common import logger
from wahwah.physics.device import load_device
from wahwah.io import read_arrays, write_arrays
from wahwah.control.landscape import grid_axes, landscape, make_panel

log = logger(snakemake)
p, wc = snakemake.params, snakemake.wildcards
device = load_device(p.device, int(wc.bias), p.overrides)
panel = make_panel(device, float(wc.tg), p.theta, p.pulses, p.numerics, p.landscape)
meta = {"bias_point": int(wc.bias), "tg_ns": float(wc.tg), "theta": p.theta, "landscape": p.landscape,
        "pulses": p.pulses, "numerics": p.numerics}
start = time.perf_counter()
if snakemake.rule == "landscape_measured":
    from wahwah.experiments.measured_landscape import measured_procedure

    grid, _ = read_arrays(snakemake.input.landscape)
    Am, fm = grid.pop("Am"), grid.pop("fm_MHz")
    out = measured_procedure(panel, Am, fm, grid, p.procedure["n_phases"], log=log.info)
    seconds = time.perf_counter() - start
    log.info("%d points (%d valid) in %.2f s", out["valid"].size, out["valid"].sum(), seconds)
    write_arrays(snakemake.output[0], {**meta, "procedure": p.procedure}, Am=Am, fm_MHz=fm, **out)
else:
    Am, fm = grid_axes(p.landscape)
    grid = landscape(panel, Am, fm, log=log.info)
    seconds = time.perf_counter() - start
    log.info("%d points (%d valid) in %.2f s: %.2f ms per calibrated point", grid["valid"].size,
             grid["valid"].sum(), seconds, 1e3 * seconds / max(grid["valid"].sum(), 1))
    write_arrays(snakemake.output[0], meta, Am=Am, fm_MHz=fm, **grid)
