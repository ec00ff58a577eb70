"""Calibrate every gate of one bias point; write the gates table and sampled waveforms."""

from common import logger
from wahwah.physics.device import load_device
from wahwah.control.gateset import calibrate_bias_point
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, int(snakemake.wildcards.bias), p.overrides)
cfg = {"gate_times_ns": p.gate_times_ns, "pulses": p.pulses, "calibration": p.calibration,
       "numerics": p.numerics}
gates, waves = calibrate_bias_point(device, cfg, log=log.info)
meta = {"bias_point": device.bias_point, **cfg}
write_table(snakemake.output.gates, gates, meta)
write_table(snakemake.output.waveforms, waves, meta)
