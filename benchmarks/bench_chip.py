"""Median wall time of `wahwah chip` on the four-transmon example at t_g = 16 ns (the 60 s budget, one core).

Run: OMP_NUM_THREADS=1 python benchmarks/bench_chip.py [repeats]
"""

import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
COMMAND = [sys.executable, "-m", "wahwah.cli", "chip", "config/devices/four_transmon_example.yaml", "--tg", "16"]


def main(repeats: int = 3) -> None:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run(COMMAND, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t0)
    print(f"wahwah chip (four_transmon_example, t_g 16 ns, both thetas): median {np.median(times):.1f} s of "
          f"{repeats} ({', '.join(f'{t:.1f}' for t in times)} s)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
