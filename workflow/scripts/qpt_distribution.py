"""The paper's QPT protocol repeated with fresh seeds for one scenario (issue 19, §4): F_gate of every repeat."""

import time

import numpy as np
import pandas as pd

from common import logger, rb_system_of
from wahwah.analysis.qpt_distribution import repeat_fidelities
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.qpt import PREPARATIONS, PRE_ROTATIONS, ideal_unitary, qa_sequences, qa_train, scenarios
from wahwah.experiments.qpt_distribution import repeat_sequences, shot_rng, simulate_repeats
from wahwah.experiments.readout import pulse_specs, superops_of
from wahwah.io import write_table
from wahwah.physics.device import resolve
from wahwah.physics.readout import readout_model

log = logger(snakemake)
p, w = snakemake.params, snakemake.wildcards
qpt, rb, s, dist = p.qpt, p.rb, p.settings, p.qpt["distribution"]
tg, repeats, key = float(dist["tg_ns"]), int(dist["repeats"]), (w.scenario, w.parameters)
system, coupling = rb_system_of(snakemake)
specs = pulse_specs(pd.read_csv(snakemake.input.gates), pd.read_csv(snakemake.input.pulses12), "qb", tg,
                    rb["drag_parameters"])
pulses = superops_of(system, "qb", specs, s["cache_dir"])
t_idle = 1e3 * np.asarray(dist["t_idle_us"] if dist["t_idle_us"] is not None else qpt["t_idle_us"])
rows = scenarios(pd.read_csv(snakemake.input.rb_gates), rb["drag_parameters"], qpt["wahwah_parameters"])[key]
seqs = repeat_sequences(qpt, tg, t_idle.max(), dist["seed"], repeats)
train = None if rows is None else qa_train(system, rows, qa_sequences(qpt, tg, t_idle.max()), qpt["tb_ns"],
                                           cache_dir=s["cache_dir"])
start = time.perf_counter()
# true idling is read out twice as often: pairs of its repeats are the protocol's null (analysis.qpt_distribution)
sims = simulate_repeats(system, pulses, t_idle, train, seqs, repeats, dist["batch"], log.info)
sims = sims * 2 if rows is None else sims
log.info("%s (%s): %d repeats simulated in %.1f s", *key, repeats, time.perf_counter() - start)

# the readout and its calibration as the tomography stage has them (qpt_analyse)
raw_device = load_device_file(p.device, p.overrides)
readout = readout_model(resolve(raw_device, rb["bias_point"], p.device), raw_device, "qb")
ro = pd.read_csv(snakemake.input.readout)
ro = ro[ro.transmon == "qb"]
beta_cal = np.array([[ro[(ro.quadrature == q) & (ro.level == j)].beta_calibrated.iloc[0] for j in range(3)]
                     for q in ("I", "Q")])
preps = [ideal_unitary(x) for x in PREPARATIONS.values()]
rots = [ideal_unitary(x) for x in PRE_ROTATIONS.values()]
n_meas = qpt["trains"] * qpt["randomisations"]
out = []
for r, sim in enumerate(sims):
    pops, chan = sim["populations"], sim["channel_out"]
    if rows is None:  # true idling: one process, measured as often as the 64 sequences of a Q_a scenario
        pops, chan = np.repeat(pops, n_meas, axis=0), np.repeat(chan, n_meas, axis=0)
    for f in repeat_fidelities(pops, chan, readout, beta_cal, qpt["shots_per_sequence"], shot_rng(dist["seed"], r, key),
                               preps, rots):
        out.append({"scenario": w.scenario, "parameters": w.parameters, "repeat": r, "tg_ns": tg,
                    "t_idle_us": sim["t_idle_ns"][f.pop("t_index")] / 1e3, **f})
log.info("%s (%s): %d repeats read out and inverted, %.1f s in all", *key, len(sims), time.perf_counter() - start)
write_table(snakemake.output[0], pd.DataFrame(out),
            {"qpt": qpt, "distribution": dist, "lambda1_qb_drive_on_qa": coupling, "shots": qpt["shots_per_sequence"],
             "sequences_per_repeat": n_meas})
