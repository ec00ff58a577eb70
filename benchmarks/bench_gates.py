"""Median timings of the foundation's hot paths: one pulse propagator and one calibration.

Run: python benchmarks/bench_gates.py [repeats]
"""

import sys
import time
from pathlib import Path

import numpy as np

from wahwah.physics.device import load_device
from wahwah.control.gates import calibrate
from wahwah.physics.model import driven_pair
from wahwah.physics.propagate import pulse_propagator
from wahwah.physics.pulses import Shape

ROOT = Path(__file__).resolve().parents[1]


def median_seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main(repeats: int = 20) -> None:
    device = load_device(ROOT / "config/devices/vesterinen2014.yaml", 1)
    for levels in (3, 4):
        pair = driven_pair(device, "qa", levels)
        shape = Shape(16.0, 0.9, 25.0, 1.85)
        prop = median_seconds(lambda: pulse_propagator(pair["qa"], shape, 0.7, 0.2), repeats)
        fixed = median_seconds(lambda: calibrate(pair["qa"], shape, np.pi / 2, 1.0, 0.2, fix_beta=True), repeats)
        free = median_seconds(lambda: calibrate(pair["qa"], shape, np.pi / 2, 1.0, 0.2), repeats)
        print(f"d={levels}: pulse propagator (16 ns, dt 0.2 ns) {prop * 1e3:.3f} ms; "
              f"calibration A only {fixed * 1e3:.1f} ms; A and beta {free * 1e3:.1f} ms "
              f"(medians of {repeats})")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
