"""The paper's RB protocol repeated with fresh seeds for one case, Pauli set and device model (issue 19, §2):
fits of every repeat.

Model ``supplement`` (or whatever the run's own model is) plays the RB stage's gate set on the RB stage's
system; ``calibrated`` (beside the supplement's) writes the inference stage's posterior mean into the
device, recalibrates the gate set as the predictive check does (``experiments.predictive.gate_set``) and
computes §1's exact quantities of the case on it.
"""

import json
import time

import numpy as np
import pandas as pd

from common import logger, rb_system_of, resolved_noise
from wahwah.analysis.leakage_rates import Channels, exact_case
from wahwah.analysis.protocol import fit_repeats
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.predictive import gate_set, member_system
from wahwah.experiments.protocol import PROTOCOL_CASES, protocol_case, read_out, run_protocol
from wahwah.experiments.rb import buffers, compensation, pulse_pairs
from wahwah.io import write_table

log = logger(snakemake)
p, w = snakemake.params, snakemake.wildcards
rb, s, proto = p.rb, p.settings, p.protocol
case, target = protocol_case(w.case, rb["drag_parameters"])
tb = float(buffers(case.mode, p.tg, rb)[0])
keys = {**case.rows_for(target), "pauli_set": w.pauli, "tg_ns": p.tg, "tb_ns": tb, "ts_ns": 2 * (p.tg + tb)}
start = time.perf_counter()
if p.posterior_mean:
    post = json.loads(open(snakemake.input.posterior).read())
    theta = dict(zip(post["parameters"], map(float, post["posterior_mean"])))
    device, system = member_system(load_device_file(p.device, p.overrides), theta, p.cfg, resolved_noise(snakemake, s))
    table = gate_set(device, p.cfg, p.tg)
    coupling = theta.get("lambda1_qb_drive_on_qa")
    pulses = pulse_pairs(system, table, s["cache_dir"])
    comp = compensation(table, case, rb["virtual_z"])
    channels = Channels(system, target, {d[0]: pulses[d] for d in case.drives}, comp)
    exact_row = pd.Series(exact_case(channels, case, target, p.tg, tb, w.pauli, rb)[0])
    log.info("posterior-mean gate set and exact quantities in %.1f s: eps_exact %.4g", time.perf_counter() - start,
             exact_row.eps_exact)
else:
    system, coupling = rb_system_of(snakemake)
    table = pd.read_csv(snakemake.input.gates)
    pulses = pulse_pairs(system, table, s["cache_dir"])
    comp = compensation(table, case, rb["virtual_z"])
    exact = pd.read_csv(snakemake.input.exact)
    sel = np.ones(len(exact), bool)
    for k, v in keys.items():
        sel &= np.isclose(exact[k], v) if isinstance(v, float) else (exact[k].astype(str) == str(v)).to_numpy()
    exact_row = exact[sel].iloc[0]
n, f = run_protocol(system, case, target, pulses, comp, w.pauli, p.tg, tb, rb, p.repeats, proto["seed"])
log.info("%d repeats x %d sequences simulated in %.1f s", *f.shape[:2], time.perf_counter() - start)
_, paper_eps, paper_estimator = PROTOCOL_CASES[w.case]
frames = []
for i, shots in enumerate(p.shots):
    rng = np.random.default_rng(np.random.SeedSequence([proto["seed"], shots, list(PROTOCOL_CASES).index(w.case)]))
    fits = fit_repeats(n, read_out(f, shots, rng), ["standard", "leakage"], proto["bootstrap_resamples"],
                       proto["seed"], exact_row.to_dict())
    frames.append(fits.assign(case=w.case, shots=shots, **keys, paper_eps=paper_eps, paper_estimator=paper_estimator,
                              eps_exact=exact_row.eps_exact, A_predicted=exact_row.A_predicted,
                              device_model=p.device_model))
    log.info("shots %d: fitted in %.1f s", shots, time.perf_counter() - start)
out = pd.concat(frames, ignore_index=True)
first = ["case", "model", "repeat", "eps", "A", "alpha", "gamma", "converged"]
write_table(snakemake.output[0], out[first + [c for c in out.columns if c not in first]],
            {"rb": rb, "protocol": proto, "repeats": p.repeats, "shots": p.shots, "device_model": p.device_model,
             "lambda1_qb_drive_on_qa": coupling})
