"""True and calibrated readout beta of both transmons, shot noise sigma (results/tables/readout.csv)."""

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.readout import calibration_rows, pulse_specs
from wahwah.io import write_table
from wahwah.physics.device import TRANSMONS

log = logger(snakemake)
p, i = snakemake.params, snakemake.input
ro = p.readout
system = open_system_of(snakemake, p.bias_point)
raw = load_device_file(p.device, p.overrides)
gates, pulses12 = pd.read_csv(i.gates), pd.read_csv(i.pulses12)
rows = []
for n, k in enumerate(TRANSMONS):
    rng = np.random.default_rng([ro["seed"], n, 0])  # per transmon; 0: the calibration
    specs = pulse_specs(gates, pulses12, k, ro["tg_ns"])
    rows += calibration_rows(system, raw, specs, k, ro["shots"], rng, ro["buffer_ns"], p.settings["cache_dir"])
    for r in rows[-6:]:
        log.info("%s %s level %d: beta true %.5f calibrated %.5f (prepared %.5f), sigma %.4f", k, r["quadrature"],
                 r["level"], r["beta_true"], r["beta_calibrated"], r["prepared_population"], r["sigma_shot"])
write_table(snakemake.output[0], pd.DataFrame(rows),
            {"readout": ro, "bias_point": p.bias_point, "numerics": p.numerics,
             "correlation_time_us": {k: v for k, v in p.settings["correlation_time_us"].items()},
             "units": "voltages in units of the probe amplitude transmitted far from resonance"})
