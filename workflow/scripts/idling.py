"""True idling of one transmon: simulated F1, F2 against the supplement's model."""

import numpy as np

from common import logger, open_system_of
from wahwah.analysis.idling import idle_fidelities
from wahwah.io import write_table

log = logger(snakemake)
p = snakemake.params
s = p.settings
system = open_system_of(snakemake)
times = np.linspace(0.0, s["idling"]["t_max_us"], s["idling"]["points"])
frame = idle_fidelities(system, s["idling"]["transmon"], times)
log.info("max |F2 sim - model| = %.3g", (frame.simulated - frame.model)[frame.quantity == "F2"].abs().max())
write_table(snakemake.output[0], frame, {"settings": s})
