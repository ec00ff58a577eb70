"""The RB gate set at one t_g: pulses, their own virtual Z and the phase each induces on the other transmon."""

import json

import numpy as np
import pandas as pd

from common import logger, open_system_of
from wahwah.control.gates import pulse_virtual_z
from wahwah.control.gateset import rb_operating_points, rb_pulses
from wahwah.experiments.virtualz import VirtualZRun, rb_phase_table, with_coupling
from wahwah.io import write_table
from wahwah.physics.engine import gate_superops
from wahwah.physics.model import driven_transmon
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS

log = logger(snakemake)
p = snakemake.params
rb, s = p.rb, p.settings
tg = float(snakemake.wildcards.tg)
system = open_system_of(snakemake, rb["bias_point"])
coupling = json.load(open(snakemake.input.coupling))["used"]
system = with_coupling(system, "qb", "qa", coupling)
gates = pd.read_csv(snakemake.input.gates)
optima = pd.read_csv(snakemake.input.optima)
points = rb_operating_points(optima[optima.bias_point == rb["bias_point"]], p.n_pulses)
pulses = rb_pulses(system.device, gates, points, tg, rb["drag_parameters"], rb["wahwah_parameters"], p.cfg)
levels, dt = p.numerics["levels"], p.numerics["dt_ns"]
superops = [gate_superops(system, q.shape, q.amplitude, q.carrier, s["cache_dir"]) for q in pulses]
own = [pulse_virtual_z(driven_transmon(system.device, q.carrier, q.carrier, levels), q.shape, q.amplitude,
                       THETAS[q.theta], dt) for q in pulses]
run = VirtualZRun(system, gates, {"tg_ns": tg, "parameters": rb["drag_parameters"]}, s["virtual_z"], s["cache_dir"])
table = rb_phase_table(run, system, pulses, superops, own)
table["Am"] = [q.shape.Am for q in pulses]
table["fm_MHz"] = [q.shape.fm_MHz for q in pulses]
table["beta_ns"] = [q.shape.beta_ns for q in pulses]
table["sigma_ns"] = [q.shape.sigma for q in pulses]
table["edge_offset"] = [q.shape.edge_offset for q in pulses]
table["A_theta_MHz"] = [q.amplitude * MHZ_PER_RAD_NS for q in pulses]
table["lambda1_qb_drive_on_qa"] = coupling
sel = points[np.isclose(points.tg_ns, tg)]
log.info("operating points:\n%s\n%s", sel.to_string(), table.to_string())
write_table(snakemake.output.gates, table, {"rb": rb})
write_table(snakemake.output.points, sel, {"rb": rb, "n_pulses": p.n_pulses})
