"""One Fig. S3 landscape panel: max_phi P2b over (A_m, f_m) at one bias point, t_g and theta."""

import time

from common import logger
from wahwah.physics.device import load_device
from wahwah.io import write_arrays
from wahwah.control.landscape import grid_axes, landscape, make_panel

log = logger(snakemake)
p, wc = snakemake.params, snakemake.wildcards
device = load_device(p.device, int(wc.bias), p.overrides)
panel = make_panel(device, float(wc.tg), p.theta, p.pulses, p.numerics, p.landscape)
Am, fm = grid_axes(p.landscape)
start = time.perf_counter()
grid = landscape(panel, Am, fm, log=log.info)
seconds = time.perf_counter() - start
log.info("%d points (%d valid) in %.2f s: %.2f ms per calibrated point", grid["valid"].size,
         grid["valid"].sum(), seconds, 1e3 * seconds / max(grid["valid"].sum(), 1))
meta = {"bias_point": int(wc.bias), "tg_ns": float(wc.tg), "theta": p.theta, "landscape": p.landscape,
        "pulses": p.pulses, "numerics": p.numerics,
        "seconds": seconds}
write_arrays(snakemake.output[0], meta, Am=Am, fm_MHz=fm, **grid)
