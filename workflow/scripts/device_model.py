"""Resolve the device at one bias point and write its model parameters (JSON)."""

from common import logger
from wahwah.physics.device import load_device
from wahwah.report.device_summary import device_summary
from wahwah.io import write_json

log = logger(snakemake)
p = snakemake.params
device = load_device(p.device, int(snakemake.wildcards.bias), p.overrides)
summary = device_summary(device, p.levels)
log.info("delta/2pi = %.3f MHz", summary["delta_MHz"])
write_json(snakemake.output[0], summary)
