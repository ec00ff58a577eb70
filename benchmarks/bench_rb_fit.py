"""Benchmark of rule rb_fit's fits: all cases of a decays file batched (fit_cases) against one case at a time.

    OMP_NUM_THREADS=1 python benchmarks/bench_rb_fit.py results/rb/decays/tg16_experiment.npz [--repeat 3]

Both ways fit every case with every model and its bootstrap (config ``rb.bootstrap_resamples``
and ``rb.seed`` as the rule) and must agree: the script checks that the point estimates are equal
and the intervals within 1e-8, then prints the median CPU and wall time of each.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from wahwah.analysis.rb import fit_case, fit_cases  # noqa: E402
from wahwah.io import read_arrays  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("decays", help="an rb_simulate .npz (results/rb/decays/tg<t>_<pauli>.npz)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--resamples", type=int, default=200)
    parser.add_argument("--seed", type=int, default=2014)
    args = parser.parse_args()
    arrays, _ = read_arrays(args.decays)
    names = sorted({k.split("#")[0] for k in arrays})
    cases = [(arrays[f"{x}#n_pi2"], arrays[f"{x}#fidelity"]) for x in names]
    seeds = [args.seed + i for i in range(len(cases))]
    ways = {"batched": lambda: fit_cases(cases, args.resamples, seeds),
            "one by one": lambda: [fit_case(n, f, args.resamples, s) for (n, f), s in zip(cases, seeds)]}
    times, results = {k: [] for k in ways}, {}
    for _ in range(args.repeat):
        for name, run in ways.items():
            start, cpu = time.perf_counter(), time.process_time()
            results[name] = run()
            times[name].append((time.process_time() - cpu, time.perf_counter() - start))
    for a, b in zip(results["batched"], results["one by one"]):
        x, y = a.select_dtypes("number").to_numpy(float), b.select_dtypes("number").to_numpy(float)
        assert np.allclose(x, y, rtol=1e-8, atol=0, equal_nan=True) and a.selected.equals(b.selected)
    for name, t in times.items():
        print(f"{name}: {len(cases)} cases, median {statistics.median(c for c, _ in t):.2f} s CPU, "
              f"{statistics.median(w for _, w in t):.2f} s wall ({args.repeat} runs)")


if __name__ == "__main__":
    main()
