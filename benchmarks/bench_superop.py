"""Timing of the open-system engine (issue 4, section 7); prints medians of repeated runs.

Run: OMP_NUM_THREADS=1 PYTHONPATH=src python benchmarks/bench_superop.py [--repeats 7]
Targets: one gate superoperator (one transmon, one ensemble member, at the converged
step) <= 100 ms; applying a cached gate to a density matrix <= 0.1 ms.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from wahwah.physics.device import load_device
from wahwah.physics.engine import Register, gate_superops, system_from_settings
from wahwah.config.runconfig import validate_run_config
from wahwah.control.gates import calibrate
from wahwah.physics.model import driven_transmon
from wahwah.physics.pulses import Shape
from wahwah.physics.superop import open_transmon, pulse_superop, vec, with_phase

ROOT = Path(__file__).resolve().parents[1]


def median_time(fn, repeats: int, inner: int = 1) -> float:
    """Median over ``repeats`` of the mean time of ``inner`` calls, seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - start) / inner)
    return float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--dt-ns", type=float, default=0.2)
    args = parser.parse_args()
    import os

    import yaml

    os.chdir(ROOT)
    cfg, _ = validate_run_config(yaml.safe_load((ROOT / "config/config.yaml").read_text()), ["config/config.yaml"])
    settings = {**cfg["decoherence"], "superop_dt_ns": args.dt_ns}
    device = load_device(ROOT / cfg["device"], settings["bias_point"])
    system = system_from_settings(device, cfg["numerics"], settings)
    levels = cfg["numerics"]["levels"]
    op = driven_transmon(device, "qa", "qa", levels)
    gate = calibrate(op, Shape(16.0, 0.9, 12.5, 0.9), np.pi, 1.0, args.dt_ns, fix_beta=True)
    shape, amp = gate.shape, gate.amplitude
    one = open_transmon(driven_transmon(device, "qb", "qa", levels), system.noise["qb"], system.detunings["qb"][:1])
    members = {k: len(w) for k, w in system.weights.items()}
    rows = [("gate superoperator, 1 transmon x 1 member (16 ns, Q_a Wah-Wah pi on Q_b)", "ms",
             1e3 * median_time(lambda: pulse_superop(one, shape, amp, args.dt_ns), args.repeats)),
            (f"gate superoperators, both transmons x all members {members} (incl. Liouvillian set-up)", "ms",
             1e3 * median_time(lambda: gate_superops(system, shape, amp, "qa"), args.repeats))]
    g = gate_superops(system, shape, amp, "qa")
    s = g.superops["qb"][0]
    rho = vec(np.diag([0.5, 0.5] + [0.0] * (levels - 2)).astype(complex))
    rows.append((f"apply a cached gate to a density matrix ({levels**2} x {levels**2} @ {levels**2})", "us",
                 1e6 * median_time(lambda: s @ rho, args.repeats, 10000)))
    rows.append(("apply with phase / start-time conjugation", "us",
                 1e6 * median_time(lambda: with_phase(s, 1.234) @ rho, args.repeats, 10000)))
    stack, rhos = g.superops["qb"], np.broadcast_to(rho, (len(g.superops["qb"]), levels**2)).copy()
    rows.append((f"apply with conjugation to all {len(stack)} Q_b members", "us",
                 1e6 * median_time(lambda: np.einsum("mij,mj->mi", with_phase(stack, 1.234), rhos), args.repeats, 2000)))
    rows.append(("exact idle superoperator, all Q_a members (quasi-static)", "us",
                 1e6 * median_time(lambda: system.idle("qa", 123.0), args.repeats, 200)))
    rows.append(("exact idle of all Q_b member states (with jumps if correlated)", "us",
                 1e6 * median_time(lambda: system.idle_apply("qb", 123.0, rhos), args.repeats, 200)))
    ground = np.eye(levels)[0]
    reg = Register(system, {"qa": ground, "qb": ground})
    rows.append(("Register: one pulse on both transmons (all members, conjugation, jumps)", "us",
                 1e6 * median_time(lambda: reg.pulse(g, 0.3), args.repeats, 200)))
    print(f"medians of {args.repeats} repeats, dt = {args.dt_ns} ns, members {members}, "
          f"correlation times {settings['correlation_time_us']} us")
    for name, unit, value in rows:
        print(f"{value:10.3f} {unit:3s} {name}")


if __name__ == "__main__":
    main()
