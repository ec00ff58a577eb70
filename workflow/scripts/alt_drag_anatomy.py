"""Anatomy of Q_b's error per step in alternating RB with Q_a DRAG pulses (issue 19, §3): per-pulse leakage, Fig. 2's
train against the relative phase, the split of the exact EPS, the virtual-Z schemes, the spread over sequences."""

import time

import numpy as np
import pandas as pd

from common import logger, rb_system_of
from wahwah.analysis.anatomy import COLUMNS, anatomy
from wahwah.experiments.protocol import protocol_case
from wahwah.experiments.rb import KEY_COLUMNS, buffers
from wahwah.experiments.rb_sequences import from_arrays
from wahwah.io import read_arrays, write_table

log = logger(snakemake)
p = snakemake.params
rb, s = p.rb, p.settings
system, coupling = rb_system_of(snakemake)
table = pd.read_csv(snakemake.input.gates)
case, target = protocol_case("qb_alternating_drag", rb["drag_parameters"])
tb = float(buffers(case.mode, p.tg, rb)[0])  # the shortest alternating t_b
key = {**case.rows_for(target), "pauli_set": p.pauli_set, "tg_ns": p.tg, "tb_ns": tb, "ts_ns": 2 * (p.tg + tb)}
name = "|".join(str(key[c]) for c in KEY_COLUMNS)
raw, _ = read_arrays(snakemake.input.decays)
observed = {k: raw[f"{name}#{k}"] for k in ("n_pi2", "fidelity", "P2_target")}
seq_raw, _ = read_arrays(snakemake.input.sequences)
sequences = {k: from_arrays(seq_raw, k, p.pauli_set) for k in ("qa", "qb")}


def of_case(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``frame`` with this case's key columns."""
    sel = np.ones(len(frame), bool)
    for k, v in key.items():
        sel &= np.isclose(frame[k], v) if isinstance(v, float) else (frame[k].astype(str) == str(v)).to_numpy()
    return frame[sel]


exact = of_case(pd.read_csv(snakemake.input.exact_decays)).sort_values("n_pi2")
exact = {"n_pi2": exact.n_pi2.to_numpy(), "fidelity": exact.fidelity_exact.to_numpy(), "P2": exact.P2_exact.to_numpy()}
start = time.perf_counter()
rows, curves = anatomy(system, table, case, p.pauli_set, p.tg, tb, sequences, observed, p.anatomy, p.train, rb,
                       exact, s["cache_dir"], log=lambda m: log.info("%.1f s: %s", time.perf_counter() - start, m))
stage = of_case(pd.read_csv(snakemake.input.exact))
full = next(r["value"] for r in rows if r["part"] == "step" and r["variant"] == "full" and r["quantity"] == "eps_exact")
log.info("eps_exact %.6f, the RB stage's %.6f", full, stage.eps_exact.iloc[0])
out = pd.DataFrame(rows).reindex(columns=COLUMNS)
out = pd.concat([out, pd.DataFrame([key] * len(out))], axis=1)
meta = {"rb": rb, "anatomy": p.anatomy, "train": p.train, "tg_ns": p.tg, "tb_ns": tb, "pauli_set": p.pauli_set,
        "lambda1_qb_drive_on_qa": coupling}
write_table(snakemake.output.table, out, meta)
write_table(snakemake.output.curves, pd.DataFrame(curves).assign(**key), meta)
log.info("%d rows in %.1f s", len(out), time.perf_counter() - start)
