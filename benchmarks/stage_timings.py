"""Per-stage wall times of the last workflow run, from Snakemake's benchmark files (results/benchmarks/*.tsv).

Prints a Markdown table (rule, jobs, summed and longest wall time in s), the one the README shows.
Run after `snakemake --cores 2`: `python benchmarks/stage_timings.py`.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pandas as pd

RULES = ["landscape_optimum", "landscape", "calibrate_gates", "stroboscopic", "superops", "coherence", "virtual_z",
         "idling", "rb_sequences", "rb_noise", "rb_gates", "rb_simulate", "rb_fit", "rb_budget", "readout_pulses12",
         "readout_calibration", "readout_tuneup", "qpt_simulate", "qpt_analyse", "qpt_budget", "rb_exact", "protocol_run",
         "inference_fit", "inference_predict", "inference_profile"]


def rule_of(name: str) -> str:
    """The rule a benchmark file belongs to (longest matching rule name prefix)."""
    matches = [r for r in RULES if re.match(rf"{r}(_|$)", name)]
    return max(matches, key=len) if matches else name


def main(folder: str = "results/benchmarks") -> None:
    rows = []
    for f in sorted(Path(folder).glob("*.tsv")):
        s = pd.read_csv(f, sep="\t")["s"].iloc[-1]
        rows.append({"rule": rule_of(f.stem), "seconds": float(s)})
    if not rows:
        sys.exit(f"no benchmark files in {folder}: run the workflow first")
    t = pd.DataFrame(rows).groupby("rule", sort=False).seconds.agg(["count", "sum", "max"])
    print("| rule | jobs | summed wall time (s) | longest job (s) |\n|---|---|---|---|")
    for rule, r in t.sort_values("sum", ascending=False).iterrows():
        print(f"| {rule} | {int(r['count'])} | {r['sum']:.1f} | {r['max']:.1f} |")
    print(f"| total (CPU-bound jobs, 2 cores in parallel) | {int(t['count'].sum())} | {t['sum'].sum():.1f} | |")


if __name__ == "__main__":
    main(*sys.argv[1:])
