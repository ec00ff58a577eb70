"""Accuracy and median timings of simultaneous driving (issue 15): the per-transmon propagators against the
27-dim joint space, the relative-phase interpolant's convergence in K, and the hot paths of the chip stage.

Run: python benchmarks/bench_simultaneous.py [repeats]
"""

import sys
from pathlib import Path

import numpy as np

from wahwah.control.gates import calibrate
from wahwah.physics.device import load_device
from wahwah.physics.engine import open_system
from wahwah.physics.model import driven_transmon
from wahwah.physics.multitone import Tone, pair_superops, transmon_propagator, transmon_superop
from wahwah.physics.pulses import THETAS, Shape

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from bench_gates import median_seconds  # noqa: E402  (benchmarks/ is the script's folder)
from test_multitone import NAMES, TONES, WINDOW, joint_propagator  # noqa: E402


def main(repeats: int = 3) -> None:
    chip = load_device(ROOT / "config" / "devices" / "four_transmon_example.yaml", 1)
    joint = joint_propagator(chip)
    for dt in (0.02, 0.01, 0.005):
        us = [transmon_propagator(chip, k, TONES, 3, dt, WINDOW) for k in NAMES]
        print(f"3 transmons, d = 3, dt = {dt:g} ns: max |kron(U_k) - U_joint| = "
              f"{np.abs(np.kron(np.kron(us[0], us[1]), us[2]) - joint).max():.2e}")
    levels, dt = 4, 0.2
    pulses = {}
    for k in ("qa", "qb"):
        for th in THETAS:
            g = calibrate(driven_transmon(chip, k, k, levels), Shape(16.0, beta_ns=0.5), THETAS[th],
                          chip.lambdas(k, k, levels)[0], dt)
            pulses[(k, th)] = (g.shape, g.amplitude)
    system = open_system(chip, levels, dt, 4.0, 1e-4, correlation_time_us={"qa": None, "qb": 1.0})
    rng = np.random.default_rng(1)
    phases = rng.uniform(0, 2 * np.pi, (2, 4))
    for th in THETAS:
        first, second = Tone("qa", *pulses[("qa", th)]), Tone("qb", *pulses[("qb", th)])
        direct = {k: [transmon_superop(chip, k, [Tone("qa", first.shape, first.amplitude, a),
                                                 Tone("qb", second.shape, second.amplitude, b)],
                                       levels, dt, system.noise[k], system.detunings[k]) for a, b in phases.T]
                  for k in ("qa", "qb")}
        for K in (3, 5, 7, 9, 11, 13, 15):
            pair = pair_superops(system, first, second, ("qa", "qb"), K)
            err = {k: max(np.abs(pair.superop(k, a, b) - d).max() for (a, b), d in zip(phases.T, direct[k]))
                   for k in ("qa", "qb")}
            print(f"DRAG {th} pair, levels 4, K = {K:2d}: max |S_interp - S_direct| qa {err['qa']:.1e}, "
                  f"qb {err['qb']:.1e}")
    first, second = Tone("qa", *pulses[("qa", "pi")]), Tone("qb", *pulses[("qb", "pi")])
    t = median_seconds(lambda: pair_superops(system, first, second, ("qa", "qb"), 15), repeats)
    print(f"pair_superops (K = 15, both transmons, M = {len(system.detunings['qa'])} + "
          f"{len(system.detunings['qb'])} members): median {t:.2f} s")
    t = median_seconds(lambda: [transmon_propagator(chip, k, TONES, 3, 0.005, WINDOW) for k in NAMES], repeats)
    print(f"three closed propagators, dt = 0.005 ns over 20 ns: median {1e3 * t:.1f} ms")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
