"""Benchmark of the Fig. S3 landscapes: ms per calibrated grid point, and the default set's wall time.

    OMP_NUM_THREADS=1 PYTHONPATH=src python benchmarks/bench_landscape.py [--repeat 5] [--workflow]

Per point: one panel of the default grid (41 x 41, 200 phases; bias point 1, t_g = 16 ns,
theta = pi by default) on one core, ``--repeat`` times; the median of panel time over
calibrated (valid) points is reported, wall clock and CPU time (the process's own, which
other jobs on a busy machine inflate less). ``--workflow`` then rebuilds every landscape panel
of config/config.yaml with ``snakemake --cores 2 --forcerun landscape`` and reports its wall time.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from wahwah.physics.device import load_device  # noqa: E402
from wahwah.control.landscape import grid_axes, landscape, make_panel  # noqa: E402
from wahwah.config.runconfig import validate_run_config  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--bias", type=int, default=1)
    parser.add_argument("--tg", type=float, default=16.0)
    parser.add_argument("--theta", default="pi", choices=["pi", "pi/2"])
    parser.add_argument("--workflow", action="store_true", help="also time the default landscape set")
    args = parser.parse_args()
    os.chdir(ROOT)
    config_file = "config/config.yaml"
    cfg, _ = validate_run_config(yaml.safe_load(open(config_file)), [config_file])
    device = load_device(cfg["device"], args.bias, cfg["device_overrides"])
    panel = make_panel(device, args.tg, args.theta, cfg["pulses"], cfg["numerics"], cfg["landscape"])
    Am, fm = grid_axes(cfg["landscape"])
    per_point, per_point_cpu, per_panel = [], [], []
    for k in range(args.repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        grid = landscape(panel, Am, fm)
        seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
        per_panel.append(seconds)
        per_point.append(1e3 * seconds / grid["valid"].sum())
        per_point_cpu.append(1e3 * cpu / grid["valid"].sum())
        print(f"run {k + 1}: {seconds:.2f} s for {grid['valid'].size} points ({grid['valid'].sum()} valid), "
              f"{per_point[-1]:.2f} ms per calibrated point (CPU {per_point_cpu[-1]:.2f} ms)", flush=True)
    print(f"median ms per calibrated grid point: {statistics.median(per_point):.2f} wall, "
          f"{statistics.median(per_point_cpu):.2f} CPU (panel {statistics.median(per_panel):.2f} s; "
          f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')})")
    if args.workflow:
        targets = [f"results/landscape/bias{b}_tg{float(tg):g}_{th}.npz" for b in cfg["bias_points"]
                   for tg in cfg["gate_times_ns"] for th in ("pi", "pi2")]
        start = time.perf_counter()
        subprocess.run(["snakemake", *targets, "--cores", "2", "--forcerun", "landscape", "--quiet"],
                       check=True, env={**os.environ, "OMP_NUM_THREADS": "1"})
        print(f"default landscape set ({len(targets)} panels), snakemake --cores 2: "
              f"{time.perf_counter() - start:.1f} s wall")


if __name__ == "__main__":
    main()
