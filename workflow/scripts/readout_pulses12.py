"""Calibrate the 1-2 DRAG pi and pi/2 pulses of both transmons at every gate time (results/readout/pulses12.csv)."""

import pandas as pd

from common import logger
from wahwah.control.gates12 import calibrate_12, gate12_row
from wahwah.io import write_table
from wahwah.physics.device import TRANSMONS, load_device
from wahwah.physics.pulses import THETAS, Shape

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, p.bias_point, p.overrides)
rows = []
for tg in p.gate_times:
    tg = float(tg)
    for k in TRANSMONS:
        for theta in THETAS:
            shape = Shape(tg, beta_ns=p.beta_start, sigma_ns=p.pulses["sigma_over_tg"] * tg,
                          edge_offset=p.pulses["edge_offset"])
            gate = calibrate_12(device, k, shape, THETAS[theta], p.numerics["levels"], p.numerics["dt_ns"], p.xtol)
            rows.append(gate12_row(gate, p.bias_point, tg, theta))
            log.info("%s12 %s tg=%g ns: A=%.4f MHz beta=%.4f ns error=%.2e leakage=%.2e vz=%.2e phase_0=%.3f rad",
                     k, theta, tg, rows[-1]["A_theta_MHz"], gate.shape.beta_ns, gate.gate_error, gate.leakage,
                     gate.virtual_z_rad, gate.phase_0_rad)
write_table(snakemake.output[0], pd.DataFrame(rows),
            {"bias_point": p.bias_point, "gate_times_ns": p.gate_times, "pulses": p.pulses, "numerics": p.numerics,
             "xtol": p.xtol, "beta_start_ns": p.beta_start})
