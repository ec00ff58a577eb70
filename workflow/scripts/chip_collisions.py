"""The designs of one drive of the chip and their leakage on every spectator (experiments.chip.collision_map)."""

from common import logger
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.chip import collision_map
from wahwah.io import write_table
from wahwah.physics.device import resolve

log = logger(snakemake)
p = snakemake.params
device = resolve(load_device_file(p.device), p.bias_point, p.device)
table, designs = collision_map(device, p.settings, only_drives=[snakemake.wildcards.drive], log=log.info)
meta = {"device": p.device, "device_name": device.name, "bias_point": p.bias_point, "settings": p.settings}
write_table(snakemake.output.table, table, meta)
write_table(snakemake.output.designs, designs, meta)
log.info("%d rows, %d designs", len(table), len(designs))
