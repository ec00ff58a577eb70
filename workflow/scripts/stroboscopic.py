"""Populations of both transmons through the Q_a DRAG and Wah-Wah pulse trains."""

import numpy as np
import pandas as pd

from common import logger
from wahwah.physics.device import load_device
from wahwah.control.gateset import gate_from_row, select_gate
from wahwah.io import write_table
from wahwah.physics.model import driven_pair
from wahwah.experiments.strobe import traces_frame

log = logger(snakemake)
p = snakemake.params
s = p.strobe
device = load_device(p.device, s["bias_point"], p.overrides)
pair = driven_pair(device, "qa", p.numerics["levels"])
gates = pd.read_csv(snakemake.input.gates)
phase = np.deg2rad(p.phase_step_deg)
frames = []
for envelope in ("drag", "wahwah"):
    row = select_gate(gates, tg_ns=float(s["tg_ns"]), target="qa", envelope=envelope, theta=p.theta,
                      parameters=s["pulse_parameters"])
    shape, amplitude = gate_from_row(row)
    frame = traces_frame(pair, shape, amplitude, phase, s["n_pulses"], s["buffer_ns"],
                         p.numerics["dt_ns"], envelope)
    final = frame[frame.t_ns == frame.t_ns.max()]
    p2b = final[(final.qubit == "qb") & (final.level == 2)].population.item()
    log.info("%s %s: final P2b = %.4f", envelope, p.theta, p2b)
    frames.append(frame)
write_table(snakemake.output[0], pd.concat(frames, ignore_index=True),
            {"theta": p.theta, "phase_step_deg": p.phase_step_deg, **s, "numerics": p.numerics})
