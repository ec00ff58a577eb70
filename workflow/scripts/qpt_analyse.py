"""Tomography of idling Q_b at one t_g: readout with shot noise, inversions and the true-idling model."""

from dataclasses import replace

import numpy as np
import pandas as pd

from common import logger
from wahwah.analysis.qpt import idle_model, tomography
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.qpt import PREPARATIONS, PRE_ROTATIONS, ideal_unitary
from wahwah.experiments.rb_sequences import seed_for
from wahwah.io import read_arrays, write_table
from wahwah.physics.decoherence import gaussian_tphi_us
from wahwah.physics.device import resolve
from wahwah.physics.readout import readout_model

log = logger(snakemake)
p = snakemake.params
qpt, tg = p.qpt, float(snakemake.wildcards.tg)
raw_device = load_device_file(p.device, p.overrides)
device = resolve(raw_device, p.bias_point, p.device)
readout = readout_model(device, raw_device, "qb")
ro = pd.read_csv(snakemake.input.readout)
ro = ro[ro.transmon == "qb"]
beta_cal = np.array([[ro[(ro.quadrature == q) & (ro.level == j)].beta_calibrated.iloc[0] for j in range(3)]
                     for q in ("I", "Q")])
t2 = pd.read_csv(snakemake.input.t2).set_index("transmon").loc["qb"]
qb = device.transmons["qb"]
t1, tphi = qb.T1_us, gaussian_tphi_us(replace(qb, T2_ramsey_us=t2.T2_ramsey_us))  # T_phi of the simulated Ramsey
model = idle_model(np.asarray(qpt["t_idle_us"]), t1, tphi)
arrays, _ = read_arrays(snakemake.input.raw)
t_idle = arrays["t_idle_ns"]
preps = [ideal_unitary(s) for s in PREPARATIONS.values()]
rots = [ideal_unitary(s) for s in PRE_ROTATIONS.values()]
rng = np.random.default_rng(seed_for(qpt["seed"], "qb", "experiment") + int(tg))
rows, ptm = [], []
for key in sorted({k.split("#")[0] for k in arrays if "#" in k}):
    scenario, params = key.split("|")
    pops, chan = arrays[f"{key}#populations"], arrays[f"{key}#channel_out"]
    if len(pops) == 1:  # true idling: one sequence, measured as often as the RB scenarios' 64 (same shot noise)
        n_rep = qpt["trains"] * qpt["randomisations"]
        pops, chan = np.repeat(pops, n_rep, axis=0), np.repeat(chan, n_rep, axis=0)
    out = tomography(pops, chan, readout, beta_cal, qpt["shots_per_sequence"], qpt["bootstrap_resamples"], rng,
                     preps, rots)
    for r in out:
        t = r["t_index"]
        keys = {"tg_ns": tg, "scenario": scenario, "parameters": params, "estimator": r["estimator"],
                "t_idle_ns": t_idle[t]}
        rows.append({**keys, **{k: r[k] for k in ("F_gate", "F_gate_ci_low", "F_gate_ci_high", "F1", "F2", "P_leak")},
                     "F_gate_model": model["F_gate"][t], "F1_model": model["F1"][t], "F2_model": model["F2"][t],
                     "T1_us": t1, "Tphi_us": tphi, "n_sequences": arrays[f"{key}#populations"].shape[0],
                     "n_measurements": len(pops),
                     **{k: r[k] for k in ("F1_ci_low", "F1_ci_high", "F2_ci_low", "F2_ci_high")}})
        for (i, j), v in np.ndenumerate(r["R"]):
            ptm.append({**keys, "p": i + 1, "q": j + 1, "value": v})
    log.info("%s: F_gate (lsq) at the last t_i = %.4f", key, rows[-3]["F_gate"])
meta = {"qpt": qpt, "tg_ns": tg, "T_phi_us": tphi, "T_phi_from": "simulated Ramsey fit (results/tables/t2.csv)",
        "beta_calibrated": beta_cal.tolist(), "beta_true": readout.beta.tolist(), "sigma_shot": readout.sigma}
write_table(snakemake.output.table, pd.DataFrame(rows), meta)
write_table(snakemake.output.ptm, pd.DataFrame(ptm), meta)
