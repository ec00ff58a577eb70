"""``wahwah design``: the best Wah-Wah pulse (and the optimal and robust ones) at one bias point, t_g and theta.

Parses and formats only: the procedure is :func:`wahwah.control.design.design`.
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import pandas as pd

from wahwah.analysis.calibrate import design_interval, posterior_draws
from wahwah.cli.common import (add_bias_point, add_config, add_device, add_tg, add_theta, add_threshold, columns_table,
                               minimal_config, refuse, speed_limit_ns)
from wahwah.config.configtools import ConfigError, file_setting, validate
from wahwah.config.devicefile import load_device_file
from wahwah.control.design import Design, design
from wahwah.control.landscape import grid_axes
from wahwah.control.optimal import REPORT_POINTS
from wahwah.io import write_table
from wahwah.physics.device import Device, resolve

DEFAULT_GRID = 21  # A_m x f_m points of `design` (the workflow's Fig. S3 grid is 41 x 41)

# Settings the command line sets, for error messages: key path -> option.
CLI_KEYS = {("bias_points",): "--bias-point", ("gate_times_ns",): "--tg", ("numerics", "levels"): "--levels",
            ("landscape", "n_Am"): "--grid", ("landscape", "n_fm"): "--grid", ("optimal", "basis"): "--basis",
            ("optimal", "max_amplitude_MHz"): "--max-amplitude-MHz", ("optimal", "robust_MHz"): "--robust-MHz"}


def design_settings(args) -> tuple[dict, Device]:
    """(schema-validated run settings, resolved device) of a `design` call.

    A minimal run config (the device, one bias point and gate time, no Table S3 rows)
    with the --config files merged on top, validated against the run-config schema, so
    that every setting not given takes the schema default (= config/config.yaml). Only
    the schema is checked: the workflow's stage cross-checks do not concern one panel.
    """
    files = list(args.config or [])
    cfg = minimal_config(args.device, args.bias_point, files)
    cfg["gate_times_ns"] = [args.tg]
    if args.levels is not None:
        cfg["numerics"] = {**cfg["numerics"], "levels": args.levels}
    cfg["landscape"] = {**cfg.get("landscape", {}), "n_Am": args.grid, "n_fm": args.grid}
    overrides = {"basis": args.basis, "max_amplitude_MHz": args.max_amplitude_MHz, "robust_MHz": args.robust_MHz}
    cfg["optimal"] = {**cfg.get("optimal", {}), **{k: v for k, v in overrides.items() if v is not None}}

    def where(parts: list) -> str:
        for key, option in CLI_KEYS.items():
            if tuple(parts[: len(key)]) == key:
                return f"command line ({option})"
        return file_setting(parts, files, "<schema defaults>")

    run = validate(cfg, "config", "<schema defaults>", locate=where)
    land = run["landscape"]
    k = -land["Am_min"] * (land["n_Am"] - 1) / (land["Am_max"] - land["Am_min"])
    if abs(k - round(k)) > 1e-9:
        raise ConfigError(f"command line (--grid): key 'landscape.n_Am': {args.grid} points from A_m = {land['Am_min']} to "
                          f"{land['Am_max']} miss A_m = 0 (the DRAG column); allowed: e.g. an odd number on [-1, 1]")
    if args.waveform and args.family != "optimal":
        raise ConfigError("command line (--waveform): writes the optimal pulse's samples; allowed with --family optimal")
    if args.family == "optimal":
        rate, K = run["pulses"]["sample_rate_GSps"], run["optimal"]["basis"]
        samples = args.tg * rate
        if abs(samples - round(samples)) > 1e-9:
            raise ConfigError(f"command line (--tg): t_g = {args.tg:g} ns is {samples:g} samples at "
                              f"pulses.sample_rate_GSps = {rate:g}; allowed: a whole number of samples")
        if K > round(samples):
            raise ConfigError(f"{where(['optimal', 'basis'])}: key 'optimal.basis': {K} sine terms exceed the "
                              f"{round(samples)} samples of the pulse; allowed: 2 to {round(samples)}")
    raw = load_device_file(args.device, run["device_overrides"], where(["device_overrides"]))
    device = resolve(raw, args.bias_point, args.device)
    robust, delta = run["optimal"]["robust_MHz"], abs(device.delta_MHz())
    if robust >= delta:
        raise ConfigError(f"{where(['optimal', 'robust_MHz'])}: key 'optimal.robust_MHz': a width of {robust:g} MHz "
                          f"reaches |delta|/2pi = {delta:.2f} MHz of bias point {args.bias_point} (delta would change "
                          f"sign); allowed: 0 <= D < {delta:.2f} MHz")
    return run, device


def design_table(d: Design) -> str:
    """Wah-Wah optimum beside DRAG (and Table S3's pulse when the config lists one)."""
    row = d.row
    zero = int(np.argmin(np.abs(d.Am)))
    columns = {"Wah-Wah": [row["Am_opt"], row["fm_MHz_opt"], row["beta_ns_opt"], row["A_theta_MHz_opt"],
                           row["max_P2b_opt"], row["gate_error_opt"]],
               "DRAG": [0.0, None, row["beta_ns_drag"], d.grid["A_theta_MHz"][zero, 0], row["max_P2b_drag"],
                        row["gate_error_drag"]]}
    if np.isfinite(row["Am_paper"]):
        columns["Table S3"] = [row["Am_paper"], row["fm_MHz_paper"], row["beta_ns_paper"],
                               row["A_theta_MHz_paper"], row["max_P2b_paper"], row["gate_error_paper"]]
    return columns_table(columns, ["A_m", "f_m (MHz)", "beta (ns)", "A_theta (MHz)", "max_phi P2b", "gate error"],
                         [".4f", ".3f", ".4f", ".3f", ".3e", ".3e"])


def robust_table(d: Design, robust_MHz: float) -> str:
    """The nominal Wah-Wah optimum beside the robust one: parameters, nominal and worst-case max_phi P2b over
    delta +- robust_MHz (continuous envelopes), gate error."""
    row, robust = d.row, d.robust
    pulses = {"Wah-Wah": [row[f"{k}_opt"] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")],
              "robust": [robust[k] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")]}
    columns = {}
    for name, (am, fm, beta, a) in pulses.items():
        q = d.robust_quality[name]
        columns[name] = [am, fm, beta, a, q["max_P2b"], q["worst_P2b"], q["worst_offset_MHz"], q["gate_error"]]
    return columns_table(columns, ["A_m", "f_m (MHz)", "beta (ns)", "A_theta (MHz)", "max_phi P2b",
                                   f"worst +-{robust_MHz:g} MHz", "  at offset (MHz)", "gate error"],
                         [".4f", ".3f", ".4f", ".3f", ".3e", ".3e", "+.2f", ".3e"])


def print_optimal(args, d: Design) -> None:
    """The optimal pulses beside DRAG and Wah-Wah, as played and continuous (and the --waveform file)."""
    o, settings, rate = d.optimal, d.settings["optimal"], d.settings["rate_GSps"]
    width, robust = settings["robust_MHz"], d.robust
    worst = f"{f'worst +-{width:g}':>13}" if robust is not None else ""
    print(f"  as played (zero-order hold at {rate:g} GS/s) | continuous envelope:")
    print(f"  {'':<16}{'max_phi P2b':>13}{'gate error':>13}{'peak (MHz)':>12}{worst} |{'max_phi P2b':>13}"
          f"{'gate error':>13}")
    for name in o.as_played:
        p, c = o.as_played[name], o.continuous[name]
        worst = f"{p['worst_P2b']:>13.3e}" if robust is not None else ""
        print(f"  {name:<16}{p['max_P2b']:>13.3e}{p['gate_error']:>13.3e}{p['peak']:>12.2f}{worst} |"
              f"{c['max_P2b']:>13.3e}{c['gate_error']:>13.3e}")
    for name, best in o.runs.items():
        starts = ", ".join(f"{r['start']} {r['objective']:.2f}" for r in best.starts)
        print(f"  {name}: {settings['basis']} sine terms per quadrature, bound {settings['max_amplitude_MHz']:g} MHz"
              + (f", worst case over {settings['robust_points']} delta offsets" if name != "optimal" else "")
              + f"; log objective by start: {starts}")
    print(f"  optimal pulses: {o.seconds:.1f} s")
    if args.waveform:
        numbers = o.as_played[o.exported]
        write_table(args.waveform, d.waveform(), {**d.keys, "device": args.device, "optimal": settings,
                                                  "sample_rate_GSps": rate, "max_P2b": numbers["max_P2b"],
                                                  "gate_error": numbers["gate_error"],
                                                  "worst_P2b": numbers["worst_P2b"], "peak_MHz": numbers["peak"],
                                                  "config": list(args.config or [])})
        print(f"  wrote {args.waveform}")


def posterior_devices(args, run_config) -> list[dict] | None:
    """The device mappings of ``--draws`` posterior draws of ``--posterior`` (None without it); ConfigError."""
    if not args.posterior:
        return None
    if args.draws < 2:
        raise ConfigError(f"command line (--draws): {args.draws}; allowed: >= 2 (a 68 % interval)")
    try:
        post = json.loads(open(args.posterior).read())
        raw = load_device_file(args.device, run_config["device_overrides"])
        return posterior_draws(raw, post, args.draws, run_config["inference"]["predictive"]["seed"])
    except (OSError, ValueError, KeyError) as exc:
        raise ConfigError(f"command line (--posterior): {args.posterior}: {exc}") from None


def interval_lines(d: Design, raws: list[dict], run_config: dict, args) -> list[str]:
    """Each designed pulse played as designed on the posterior draws: median and 68 % interval, and whether the
    interval lies below, above or across the threshold."""
    row, zero = d.row, int(np.argmin(np.abs(d.Am)))
    designed = {"Wah-Wah": tuple(row[f"{k}_opt"] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")),
                "DRAG": (0.0, 0.0, row["beta_ns_drag"], d.grid["A_theta_MHz"][zero, 0])}
    if np.isfinite(row["Am_paper"]):
        designed["Table S3"] = tuple(row[f"{k}_paper"] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz"))
    spread = design_interval(raws, args.bias_point, args.tg, args.theta, run_config["pulses"], run_config["numerics"],
                             run_config["landscape"], designed)
    x = args.threshold
    lines = [f"  over {len(raws)} posterior draws of {args.posterior} (the pulses as designed; median [16 %, 84 %]):"]
    for name, per in spread.items():
        text, verdicts = [], []
        for key, label in (("max_P2b", "max_phi P2b"), ("gate_error", "gate error")):
            q = per[key]
            text.append(f"{label} {q['median']:.3e} [{q['low']:.3e}, {q['high']:.3e}]")
            verdicts.append("above" if q["low"] > x else "below" if q["high"] <= x else "across")
        verdict = ("CROSSES the threshold" if "across" in verdicts else "above the threshold" if "above" in verdicts
                   else "below the threshold")
        lines.append(f"  {name:<9}{'; '.join(text)}: {verdict} {x:g}")
    return lines


def run(args) -> int:
    try:
        run_config, device = design_settings(args)
        raws = posterior_devices(args, run_config)
    except ConfigError as exc:
        return refuse(exc)
    land, settings = run_config["landscape"], run_config["optimal"]
    Am, fm = grid_axes(land)
    delta = device.delta_MHz()
    print(f"{device.name}, bias point {args.bias_point}: delta/2pi = {delta:+.1f} MHz, "
          f"2pi/|delta| = {speed_limit_ns(delta):.2f} ns; t_g = {args.tg:g} ns, theta = {args.theta}, "
          f"{run_config['numerics']['levels']} levels")
    print(f"  grid {len(Am)} x {len(fm)}: A_m {Am[0]:g} .. {Am[-1]:g}, f_m {fm[0]:g} .. {fm[-1]:g} MHz; "
          f"{land['n_pulses']} pulses, t_b = {land['buffer_ns']:g} ns, {land['n_phases']} phases", flush=True)
    d = design(device, args.tg, args.theta, run_config["pulses"], run_config["numerics"], land, settings,
               args.family)
    row, seconds = d.row, d.seconds
    print(design_table(d))
    ratio = row["max_P2b_drag"] / row["max_P2b_opt"] if row["max_P2b_opt"] > 0 else float("inf")
    print(f"  Wah-Wah / DRAG leakage: 1/{ratio:.3g}; gate-error cap {row['gate_error_cap']:.3g}; "
          f"landscape {int(d.grid['valid'].sum())}/{d.grid['valid'].size} valid points in "
          f"{seconds['landscape']:.1f} s, "
          f"optimiser ({land['optimiser_starts']} valley start(s){' + Table S3' if d.paper else ''}) "
          f"{seconds['optimum']:.1f} s")
    if d.robust is not None:
        print(f"  robust Wah-Wah: least worst case over delta {delta:+.1f} +- {settings['robust_MHz']:g} MHz "
              f"({len(d.robust_offsets_MHz)} offsets; quoted on {REPORT_POINTS}), from the worst-case map's deepest "
              f"valley and the Wah-Wah optimum, {seconds['robust']:.1f} s:")
        print(robust_table(d, settings["robust_MHz"]))
    if args.family == "optimal":
        print_optimal(args, d)
    if raws is not None:
        print("\n".join(interval_lines(d, raws, run_config, args)))
    if args.csv:
        write_table(args.csv, pd.DataFrame([row]),
                    {**d.keys, "device": args.device, "device_name": device.name, "landscape": land,
                     "pulses": {k: v for k, v in run_config["pulses"].items() if k != "table"},
                     "numerics": run_config["numerics"], "config": list(args.config or [])})
        print(f"  wrote {args.csv}")
    return 0


def _grid_size(text: str) -> int:
    n = int(text)
    if n < 3:
        raise argparse.ArgumentTypeError("must be >= 3")
    return n


def add_parser(sub) -> None:
    p = sub.add_parser(
        "design",
        help="optimise the Wah-Wah Q_a pulse at one bias point and gate time; compare with DRAG",
        description="Compute the leakage landscape max_phi P2b over (A_m, f_m) with A_theta and beta calibrated "
                    "at every point, refine its deepest valleys by Nelder-Mead (the workflow's landscape and "
                    "landscape_optimum steps) and print the best Wah-Wah pulse beside DRAG (A_m = 0); --family optimal "
                    "also optimises a sine-series pulse from both and quotes all three from their samples as the "
                    "AWG plays them (zero-order hold at pulses.sample_rate_GSps). Landscape "
                    "settings (phases, pulses, buffer, optimiser) are the run-config schema defaults, i.e. those "
                    "of config/config.yaml, unless --config gives others.")
    add_device(p)
    add_bias_point(p)
    add_tg(p)
    add_theta(p, "rotation angle of the Q_a pulse", required=True)
    p.add_argument("--levels", type=int, default=None, metavar="D",
                   help="levels per transmon, 3-8 (default: numerics.levels of --config, else 4)")
    p.add_argument("--grid", type=_grid_size, default=DEFAULT_GRID, metavar="N",
                   help="A_m and f_m grid points each; odd, so that A_m = 0 is on the grid (default: %(default)s; the workflow: 41)")
    add_config(p, "whose landscape, pulses (sigma, edge offset, Table S3 rows), numerics and device_overrides to use")
    p.add_argument("--csv", metavar="OUT.csv",
                   help="write the optimum as one row of the optima table (results/tables/wahwah_optima.csv "
                        "columns) and its settings to OUT.csv.json")
    p.add_argument("--family", choices=["wahwah", "optimal"], default="wahwah",
                   help="wahwah: the Wah-Wah optimum beside DRAG; optimal: also a sine-series pulse optimised as "
                        "played (config key optimal; docs/modelling/optimal.md), all three quoted from "
                        "their samples at pulses.sample_rate_GSps (default: %(default)s)")
    p.add_argument("--basis", type=int, default=None, metavar="K",
                   help="sine terms per quadrature of --family optimal, 2 <= K <= t_g x sample rate "
                        "(default: optimal.basis)")
    p.add_argument("--max-amplitude-MHz", type=float, default=None, metavar="A",
                   help="bound on |Omega|/2pi (MHz) of --family optimal, > 0 (default: optimal.max_amplitude_MHz)")
    p.add_argument("--robust-MHz", type=float, default=None, metavar="D",
                   help="also design for the worst case over delta +- D (MHz; Q_b's f12 moved, f01 kept), "
                        "0 <= D < |delta|: the robust Wah-Wah pulse (and with --family optimal the robust optimal "
                        "one, which --waveform then writes) beside the nominal optimum, both quoted nominal and "
                        "worst case (default: optimal.robust_MHz; offsets: optimal.robust_points)")
    p.add_argument("--posterior", metavar="posterior.json",
                   help="wahwah calibrate's (or the inference stage's) posterior, DEVICE.yaml being the device file "
                        "written with it: also quote each pulse's max_phi P2b and gate error, played as designed, "
                        "with a 68 %% interval over posterior draws, and mark an interval that crosses --threshold")
    p.add_argument("--draws", type=int, default=20, metavar="N",
                   help="posterior draws of --posterior (seed: inference.predictive.seed; default: %(default)s)")
    add_threshold(p)
    p.add_argument("--waveform", metavar="OUT.csv",
                   help="with --family optimal: write its samples (results/waveforms/ columns, envelope "
                        "'optimal') to OUT.csv and its settings and numbers to OUT.csv.json")
    p.set_defaults(func=run)
