"""Held-out RB and QPT numbers of one variant: its posterior mean and a few draws, at reduced counts."""

import json
import time

import pandas as pd

from common import logger, resolved_noise
from wahwah.analysis.inference_loo import draw_members
from wahwah.analysis.predictions import HELD_OUT, eps_rows, held_out_models, held_out_values, qpt_rows
from wahwah.config.devicefile import load_device_file
from wahwah.control.gates import CalibrationError
from wahwah.experiments.predictive import gate_set, member_system, reduced_settings, simulate_member
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_table
from wahwah.physics.parameters import PARAMETERS

log = logger(snakemake)
p = snakemake.params
loo = p.cfg["inference"]["loo"]["predictive"]
cfg = {**p.cfg, "inference": {**p.cfg["inference"], "predictive": {**p.cfg["inference"]["predictive"], **loo}}}
raw = load_device_file(p.device, p.overrides)
post = json.loads(open(snakemake.input.fit).read())
arrays, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(arrays, k, cfg["rb"]["pauli_sets"][0]) for k in ("qa", "qb")}
settings = resolved_noise(snakemake, p.settings)
reduced = reduced_settings(cfg, sequences, False)
tg = float(cfg["inference"]["predictive"]["tg_ns"])
mine = draw_members(post["parameters"], post["mean"], post["covariance"],
                    [PARAMETERS[n].unit for n in post["parameters"]], loo["draws"], loo["seed"])
rows, memo, start = [], {}, time.perf_counter()
for k, m in enumerate(mine, 1):
    device, system = member_system(raw, m["theta"], cfg, settings)
    try:
        table = gate_set(device, cfg, tg, memo)
    except CalibrationError as exc:  # a draw far out in a wide posterior: no pulse the tune-up would accept
        log.warning("[%d/%d] %s: no calibrated gate set (%s); its values are nan", k, len(mine), m["name"], exc)
        rows += [{"variant": post["variant"], "member": m["name"], "quantity": q, "value": float("nan"),
                  **{f"theta_{n}": t for n, t in m["theta"].items()}} for q in HELD_OUT]
        continue
    out = simulate_member(system, table, reduced, settings["cache_dir"])
    values = held_out_values(eps_rows(out["decays"], held_out_models), qpt_rows(out["t_idle_ns"], out["qpt"]),
                             cfg["rb"]["extrapolation_points"])
    rows += [{"variant": post["variant"], "member": m["name"], "quantity": q, "value": v,
              **{f"theta_{n}": t for n, t in m["theta"].items()}} for q, v in values.items()]
    log.info("[%d/%d] %s: alternating Q_b with DRAG %.4f, with Wah-Wah %.4f; %.1f s", k, len(mine), m["name"],
             values["rb_qb_alt_drag_eps"], values["rb_qb_alt_wahwah_eps"], time.perf_counter() - start)
write_table(snakemake.output[0], pd.DataFrame(rows), {"predictive": cfg["inference"]["predictive"],
                                                      "draws": loo["draws"], "seed": loo["seed"]})
