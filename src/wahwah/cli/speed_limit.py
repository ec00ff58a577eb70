"""``wahwah speed-limit``: the shortest t_g of DRAG, Wah-Wah and the optimal pulse at one bias point's delta (the
beyond stage's bound for one delta, :func:`wahwah.control.bound.bound`)."""

from __future__ import annotations

import time

from wahwah.cli.common import (add_bias_point, add_config, add_device, add_theta, add_threshold, fmt, minimal_config,
                               refuse, speed_limit_ns)
from wahwah.config.configtools import ConfigError, file_setting, validate
from wahwah.config.devicefile import load_device_file
from wahwah.control.bound import bound
from wahwah.control.speed_settings import (bound_settings, check_bound, check_threshold, probe_settings,
                                           pulse_settings)
from wahwah.physics.device import resolve


def run(args) -> int:
    """Shortest t_g of DRAG, Wah-Wah and the optimal pulse at one bias point's delta (the beyond stage's bound)."""
    files = list(args.config or [])
    try:
        threshold = check_threshold(args.threshold, "command line (--threshold)")
        cfg = minimal_config(args.device, args.bias_point, files)
        cfg.setdefault("gate_times_ns", [1.0])  # required by the schema; not used here
        run = validate(cfg, "config", "<schema defaults>",
                       locate=lambda parts: file_setting(parts, files, "<schema defaults>"))
        settings, optimal = bound_settings(run)
        settings = {**settings, "thresholds": [threshold], "chunks": 1,
                    "thetas": [args.theta] if args.theta else settings["thetas"]}
        rate = run["pulses"]["sample_rate_GSps"]
        check_bound(settings, rate, 1, lambda parts: file_setting(parts, files, "<schema defaults>"))
        raw = load_device_file(args.device, run["device_overrides"], file_setting(["device_overrides"], files,
                                                                                    "<schema defaults>"))
        device = resolve(raw, args.bias_point, args.device)
    except ConfigError as exc:
        return refuse(exc)
    delta = device.delta_MHz()
    tg = settings["tg_ns"]
    print(f"{device.name}, bias point {args.bias_point}: delta/2pi = {delta:+.1f} MHz, 2pi/|delta| = "
          f"{speed_limit_ns(delta):.2f} ns; threshold {threshold:g} (max_phi P2b and gate error); t_g {tg['min']:g} to "
          f"{tg['max']:g} ns in steps of {tg['step']:g} ns", flush=True)
    start = time.perf_counter()
    rows = bound(device, [delta], settings, pulse_settings(run["pulses"]), run["numerics"],
                 probe_settings(run["landscape"]), optimal, rate)
    print(f"  {'theta':<6}{'family':<9}{'shortest t_g (ns)':>19}{'max_phi P2b':>13}{'gate error':>13}"
          f"{'peak (MHz)':>12}")
    for r in rows:
        print(f"  {r['theta']:<6}{r['family']:<9}{fmt(r['tg_min_ns'], 'g'):>19}{fmt(r['max_P2b'], '.2e'):>13}"
              f"{fmt(r['gate_error'], '.2e'):>13}{fmt(r['peak_MHz'], '.1f'):>12}")
    print(f"  -: none up to {tg['max']:g} ns. DRAG and Wah-Wah: continuous envelope; optimal: as played (zero-order "
          f"hold at {rate:g} GS/s, bound {optimal['max_amplitude_MHz']:g} MHz); {time.perf_counter() - start:.1f} s")
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "speed-limit",
        help="shortest t_g of DRAG, Wah-Wah and optimal control at one bias point's delta",
        description="For each theta: the shortest gate time of the t_g grid (beyond.bound.tg_ns) at which DRAG "
                    "(every t_g), the optimised Wah-Wah pulse (speed_map's coarse grid and optimiser, bisected) and "
                    "the optimal sine-series pulse (as played, bisected below Wah-Wah's) keep max_phi P2b and the "
                    "gate error <= --threshold at the bias point's delta; the beyond stage's bound for one delta "
                    "(docs/modelling/speed_limit_map.md, 'The bound').")
    add_device(p)
    add_bias_point(p)
    add_threshold(p)
    add_theta(p, "only this angle (default: beyond.bound.thetas)")
    add_config(p, "whose beyond.bound, speed_map, landscape, optimal, pulses and numerics to use")
    p.set_defaults(func=run)
