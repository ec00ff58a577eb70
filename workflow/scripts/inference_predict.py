"""Posterior-predictive RB and QPT: the members of one chunk (posterior mean in full, draws and sensitivity reduced)."""

import json
import time

import pandas as pd

from common import logger, resolved_noise
from wahwah.analysis.predictions import eps_rows, held_out_models, held_out_values, members, partition, qpt_rows
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.predictive import gate_set, member_system, reduced_settings, simulate_member
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
p = snakemake.params
cfg, pred = p.cfg, p.cfg["inference"]["predictive"]
chunk = int(snakemake.wildcards.chunk)
raw = load_device_file(p.device, p.overrides)
post = json.loads(open(snakemake.input.posterior).read())
arrays, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(arrays, k, cfg["rb"]["pauli_sets"][0]) for k in ("qa", "qb")}
settings = resolved_noise(snakemake, p.settings)
tg = float(pred["tg_ns"])
rows, memo, twins, settings_of = [], {}, {}, {}  # gate-set rows shared by members; full members' outputs
mine = partition(members(post, pred), p.chunks)[chunk]  # full members first
start = time.perf_counter()
for k, m in enumerate(mine, 1):
    device, system = member_system(raw, m["theta"], cfg, settings)
    if m["full"] not in settings_of:  # the same experiments for every member of a count
        settings_of[m["full"]] = reduced_settings(cfg, sequences, m["full"])
    reduced = settings_of[m["full"]]
    theta = tuple(sorted(m["theta"].items()))
    out = simulate_member(system, gate_set(device, cfg, tg, memo), reduced, settings["cache_dir"], twins.get(theta))
    if m["full"]:
        twins[theta] = (reduced, out)
    values = held_out_values(eps_rows(out["decays"], held_out_models), qpt_rows(out["t_idle_ns"], out["qpt"]),
                             cfg["rb"]["extrapolation_points"])
    rows += [{"member": m["name"], "kind": m["kind"], "counts": "full" if m["full"] else "reduced",
              "quantity": q, "value": v, **{f"theta_{n}": t for n, t in m["theta"].items()}} for q, v in values.items()]
    elapsed = time.perf_counter() - start
    log.info("[%d/%d] %s (%s): alternating Q_b with DRAG %.4f, with Wah-Wah %.4f; %.1f s, about %.0f s left", k,
             len(mine), m["name"], "full" if m["full"] else "reduced", values["rb_qb_alt_drag_eps"],
             values["rb_qb_alt_wahwah_eps"], elapsed, elapsed / k * (len(mine) - k))
write_table(snakemake.output[0], pd.DataFrame(rows), {"predictive": pred, "chunk": chunk})
