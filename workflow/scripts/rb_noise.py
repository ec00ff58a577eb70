"""Q_b baseline EPS against the low-frequency noise's correlation time, and the fit of tau_c to the measured EPS."""

import numpy as np
import pandas as pd

from common import logger
from wahwah.analysis.noise import fit_correlation_time
from wahwah.analysis.rb import fit_case
from wahwah.control.gateset import select_gate
from wahwah.experiments.rb import compensation, pulse_pairs, qb_baseline_case, run_case
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_json, write_table
from wahwah.physics.device import load_device
from wahwah.physics.engine import open_system
from wahwah.physics.decoherence import NoiseModelError

log = logger(snakemake)
p = snakemake.params
rb, s, fit_cfg = p.rb, p.settings, p.rb["noise_fit"]
tg, tb = float(p.tg), float(rb["standard"]["tb_min_ns"])
device = load_device(p.device, rb["bias_point"], p.overrides)
gates = pd.read_csv(snakemake.input.gates)
rows_qb = [select_gate(gates, tg_ns=tg, target="qb", envelope="drag", theta=th, parameters=rb["drag_parameters"])
           for th in ("pi", "pi/2")]
table = pd.DataFrame(rows_qb).assign(carrier="qb", own_phase_rad=[r.virtual_z_rad for r in rows_qb], spectator="qa")
raw, _ = read_arrays(snakemake.input.sequences)
sequences = {"qb": from_arrays(raw, "qb", rb["pauli_sets"][0])}
case = qb_baseline_case(rb["drag_parameters"])
rows = []
for tau in list(fit_cfg["correlation_times_us"]) + [None]:
    try:
        system = open_system(device, p.numerics["levels"], s["superop_dt_ns"], s["t_max_us"], s["quadrature_tol"],
                             correlation_time_us={"qa": s["correlation_time_us"]["qa"], "qb": tau},
                             telegraph_states=s["telegraph_states"])
    except NoiseModelError as exc:
        log.info("tau_c = %s us: %s", tau, exc)
        rows.append({"tau_c_us": tau, "eps": np.nan, "eps_ci_low": np.nan, "eps_ci_high": np.nan,
                     "gamma_phi_per_us": np.nan, "sigma_rad_per_us": np.nan})
        continue
    _, arrays = run_case(system, case, pulse_pairs(system, table, s["cache_dir"]), sequences, tg, tb,
                         1e3 * rb["span_us"], rb["data_points"], compensation(table, case, spectators=False))
    a = next(iter(arrays.values()))
    fit = fit_case(a["n_pi2"], a["fidelity"], rb["bootstrap_resamples"], rb["seed"])
    sel = fit[fit.selected].iloc[0]
    noise = system.noise["qb"]
    rows.append({"tau_c_us": tau, "eps": sel.eps, "eps_ci_low": sel.eps_ci_low, "eps_ci_high": sel.eps_ci_high,
                 "gamma_phi_per_us": 1e3 * noise.gamma_phi, "sigma_rad_per_us": 1e3 * noise.sigma})
    log.info("tau_c = %s us: EPS = %.4g (%s)", tau, sel.eps, sel.model)
scan = pd.DataFrame(rows).assign(tg_ns=tg, tb_ns=tb, ts_ns=2 * (tg + tb), target_eps=fit_cfg["target_eps"])
finite = scan.dropna(subset=["tau_c_us"])
tau_fit = fit_correlation_time(finite.tau_c_us, finite.eps, fit_cfg["target_eps"])
log.info("fitted tau_c = %.4g us", tau_fit)
write_table(snakemake.output.scan, scan, {"rb": rb, "settings": s})
write_json(snakemake.output.fit, {"qb": tau_fit, "target_eps": fit_cfg["target_eps"], "ts_ns": 2 * (tg + tb),
                                  "measurement": "minimal standard-RB EPS of Q_b (Fig. 3b)"})
