"""The ``wahwah`` console command: design Wah-Wah pulses, check run configs, inspect devices.

The top layer of the package: it imports only the library (config, physics, control,
report, io), never the figures or the workflow. Frequencies f = omega / 2pi: GHz for
transitions, MHz for delta, A_theta and f_m; times in ns.

    wahwah design DEVICE.yaml --bias-point 1 --tg 16 --theta pi   # best Wah-Wah pulse vs DRAG
    wahwah design ... --family optimal --waveform OUT.csv         # optimal sine-series pulse, as played
    wahwah design ... --robust-MHz 2                              # also the worst case over delta +- 2 MHz
    wahwah speed-limit DEVICE.yaml --bias-point 1 --threshold 1e-3  # shortest t_g of DRAG, Wah-Wah, optimal
    wahwah chip DEVICE.yaml --tg 16 [--csv OUT.csv]                 # collision map, multi-spectator designs
    wahwah check config/config.yaml [MORE.yaml ...]                # validate as the workflow does
    wahwah device DEVICE.yaml [--bias-point N]                     # frequencies, delta, couplings
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
import pandas as pd

from wahwah.config.configtools import ConfigError, deep_merge, file_setting, key_path, load_yaml, validate
from wahwah.config.devicefile import load_device_file
from wahwah.config.runconfig import check_chip_design, table_key, validate_run_config
from wahwah.analysis.inference import check_config as check_inference_config
from wahwah.control.landscape import delta_offsets, grid_axes, landscape, make_panel
from wahwah.control.optima import optimum_row, robust_optimum
from wahwah.control.optimal import (REPORT_POINTS, optimise as optimise_optimal, peak_MHz, played, quality,
                                    waveform_table)
from wahwah.experiments.chip import collision_map, multi_gains, settings_of
from wahwah.control.speed_map import bound, bound_settings, check_bound, check_threshold, probe_settings, pulse_settings
from wahwah.io import write_table
from wahwah.physics.device import Device, resolve
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, HeldSamples
from wahwah.report.device_summary import device_summary

DEFAULT_GRID = 21  # A_m x f_m points of `design` (the workflow's Fig. S3 grid is 41 x 41)


def _read_merged(files: list[str]) -> dict:
    """The YAML files deep-merged in order (later ones win; mappings merge, lists are replaced)."""
    merged: dict = {}
    for path in files:
        merged = deep_merge(merged, load_yaml(path, "config file"))
    return merged


def speed_limit_ns(delta_MHz: float) -> float:
    """2 pi / |delta| in ns for delta / 2pi in MHz."""
    return 1e3 / abs(delta_MHz) if delta_MHz else float("inf")


# --- check ------------------------------------------------------------------------------------


def cmd_check(args) -> int:
    """Validate run config files (and their device) exactly as workflow/rules/common.smk does."""
    try:
        run, device = validate_run_config(_read_merged(args.configs), args.configs)
        if run["inference"]["enabled"]:
            check_inference_config(run, args.configs)
    except ConfigError as exc:
        print(f"invalid configuration: {exc}", file=sys.stderr)
        return 1
    times = ", ".join(f"{float(t):g}" for t in run["gate_times_ns"])
    print(f"OK: {device['name']}, bias points {', '.join(map(str, run['bias_points']))}, gate times {times} ns")
    return 0


# --- device -----------------------------------------------------------------------------------


def describe(device: Device) -> str:
    """Frequencies (GHz), delta (MHz), speed limit (ns) and drive couplings of a resolved device."""
    s = device_summary(device, levels=3)  # levels 0, 1, 2: lambda_1 and lambda_2
    delta = s["delta_MHz"]
    lines = [f"{s['name']}, bias point {s['bias_point']}"]
    for name in device.names:
        t = s["transmons"][name]
        lines.append(f"  {name}: f01 = {t['f01_GHz']:.4f} GHz, f12 = {t['f12_GHz']:.4f} GHz "
                     f"(anharmonicity {t['anharmonicity_MHz']:.1f} MHz)")
    if delta is not None:
        lines.append(f"  delta/2pi = f12_b - f01_a = {delta:+.1f} MHz; speed limit 2pi/|delta| = "
                     f"{speed_limit_ns(delta):.2f} ns")
    lines.append("  couplings (lambda_1, lambda_2) of each drive:")
    for drive in device.couplings:
        d = s["drives"][drive]
        parts = ", ".join(f"{k}: ({d['couplings'][k][0]:.3g}, {d['couplings'][k][1]:.3g})" for k in device.names)
        lines.append(f"    drive {drive} (carrier {d['carrier_GHz']:.4f} GHz): {parts}")
    return "\n".join(lines)


def cmd_device(args) -> int:
    try:
        raw = load_device_file(args.device)
        points = [args.bias_point] if args.bias_point is not None else sorted(int(k) for k in raw["bias_points"])
        devices = [resolve(raw, b, args.device) for b in points]
    except ConfigError as exc:
        print(f"invalid device: {exc}", file=sys.stderr)
        return 1
    print("\n".join(describe(d) for d in devices))
    return 0


# --- design -----------------------------------------------------------------------------------

# Settings the command line sets, for error messages: key path -> option.
CLI_KEYS = {("bias_points",): "--bias-point", ("gate_times_ns",): "--tg", ("numerics", "levels"): "--levels",
            ("landscape", "n_Am"): "--grid", ("landscape", "n_fm"): "--grid", ("optimal", "basis"): "--basis",
            ("optimal", "max_amplitude_MHz"): "--max-amplitude-MHz", ("optimal", "robust_MHz"): "--robust-MHz"}


def minimal_config(args, files: list[str]) -> dict:
    """A run config of the device and one bias point (no Table S3 rows) with the config ``files`` merged on top."""
    cfg = deep_merge({"pulses": {"table": []}, "calibration": {}, "numerics": {}, "stroboscopic": {}},
                     _read_merged(files))
    cfg.update(device=args.device, bias_points=[args.bias_point])
    return cfg


def design_settings(args) -> tuple[dict, Device]:
    """(schema-validated run settings, resolved device) of a `design` call.

    A minimal run config (the device, one bias point and gate time, no Table S3 rows)
    with the --config files merged on top, validated against the run-config schema, so
    that every setting not given takes the schema default (= config/config.yaml). Only
    the schema is checked: the workflow's stage cross-checks do not concern one panel.
    """
    files = list(args.config or [])
    cfg = minimal_config(args, files)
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


def _fmt(value, spec: str = ".4g") -> str:
    try:
        return "-" if value is None or not np.isfinite(value) else format(value, spec)
    except TypeError:
        return str(value)


def design_table(row: dict, grid: dict, Am: np.ndarray) -> str:
    """Wah-Wah optimum beside DRAG (and Table S3's pulse when the config lists one)."""
    zero = int(np.argmin(np.abs(Am)))
    columns = {"Wah-Wah": [row["Am_opt"], row["fm_MHz_opt"], row["beta_ns_opt"], row["A_theta_MHz_opt"],
                           row["max_P2b_opt"], row["gate_error_opt"]],
               "DRAG": [0.0, None, row["beta_ns_drag"], grid["A_theta_MHz"][zero, 0], row["max_P2b_drag"],
                        row["gate_error_drag"]]}
    if np.isfinite(row["Am_paper"]):
        columns["Table S3"] = [row["Am_paper"], row["fm_MHz_paper"], row["beta_ns_paper"],
                               row["A_theta_MHz_paper"], row["max_P2b_paper"], row["gate_error_paper"]]
    return _columns(columns, ["A_m", "f_m (MHz)", "beta (ns)", "A_theta (MHz)", "max_phi P2b", "gate error"],
                    [".4f", ".3f", ".4f", ".3f", ".3e", ".3e"])


def _columns(columns: dict, labels: list, specs: list) -> str:
    """A table of one column per pulse (name -> values) and one row per label, values formatted by spec."""
    lines = [f"  {'':<17}" + "".join(f"{name:>13}" for name in columns)]
    for i, (label, spec) in enumerate(zip(labels, specs)):
        lines.append(f"  {label:<17}" + "".join(f"{_fmt(col[i], spec):>13}" for col in columns.values()))
    return "\n".join(lines)


def robust_table(panel, row: dict, robust: dict, robust_MHz: float) -> str:
    """The nominal Wah-Wah optimum beside the robust one: parameters, nominal and worst-case max_phi P2b over
    delta +- robust_MHz (continuous envelopes, :func:`wahwah.control.optimal.quality`), gate error."""
    pulses = {"Wah-Wah": [row[f"{k}_opt"] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")],
              "robust": [robust[k] for k in ("Am", "fm_MHz", "beta_ns", "A_theta_MHz")]}
    columns = {}
    for name, (am, fm, beta, a) in pulses.items():
        q = quality(panel, panel.shape(am, fm, beta), a / MHZ_PER_RAD_NS, None, robust_MHz)
        columns[name] = [am, fm, beta, a, q["max_P2b"], q["worst_P2b"], q["worst_offset_MHz"], q["gate_error"]]
    return _columns(columns, ["A_m", "f_m (MHz)", "beta (ns)", "A_theta (MHz)", "max_phi P2b",
                              f"worst +-{robust_MHz:g} MHz", "  at offset (MHz)", "gate error"],
                    [".4f", ".3f", ".4f", ".3f", ".3e", ".3e", "+.2f", ".3e"])


def cmd_design(args) -> int:
    try:
        run, device = design_settings(args)
    except ConfigError as exc:
        print(f"invalid configuration: {exc}", file=sys.stderr)
        return 1
    land = run["landscape"]
    panel = make_panel(device, args.tg, args.theta, run["pulses"], run["numerics"], land)
    Am, fm = grid_axes(land)
    delta = device.delta_MHz()
    print(f"{device.name}, bias point {args.bias_point}: delta/2pi = {delta:+.1f} MHz, "
          f"2pi/|delta| = {speed_limit_ns(delta):.2f} ns; t_g = {args.tg:g} ns, theta = {args.theta}, "
          f"{run['numerics']['levels']} levels")
    print(f"  grid {len(Am)} x {len(fm)}: A_m {Am[0]:g} .. {Am[-1]:g}, f_m {fm[0]:g} .. {fm[-1]:g} MHz; "
          f"{land['n_pulses']} pulses, t_b = {land['buffer_ns']:g} ns, {land['n_phases']} phases")
    start = time.perf_counter()
    grid = landscape(panel, Am, fm)
    t_grid = time.perf_counter() - start
    paper = {table_key(r): r for r in run["pulses"]["table"]}.get(
        (args.bias_point, float(args.tg), "qa", "wahwah", args.theta))
    keys = {"bias_point": args.bias_point, "tg_ns": float(args.tg), "theta": args.theta}
    row = optimum_row(panel, keys, Am, fm, grid, paper, land["optimiser_starts"], land["optimiser_max_evals"])
    t_opt = time.perf_counter() - start - t_grid
    print(design_table(row, grid, Am))
    ratio = row["max_P2b_drag"] / row["max_P2b_opt"] if row["max_P2b_opt"] > 0 else float("inf")
    print(f"  Wah-Wah / DRAG leakage: 1/{ratio:.3g}; gate-error cap {row['gate_error_cap']:.3g}; "
          f"landscape {int(grid['valid'].sum())}/{grid['valid'].size} valid points in {t_grid:.1f} s, "
          f"optimiser ({land['optimiser_starts']} valley start(s){' + Table S3' if paper else ''}) {t_opt:.1f} s")
    settings, robust = run["optimal"], None
    if settings["robust_MHz"] > 0:
        start = time.perf_counter()
        offsets = delta_offsets(settings["robust_MHz"], settings["robust_points"])
        robust = robust_optimum(panel, Am, fm, grid, row, 1, land["optimiser_max_evals"], offsets)
        print(f"  robust Wah-Wah: least worst case over delta {delta:+.1f} +- {settings['robust_MHz']:g} MHz "
              f"({len(offsets)} offsets; quoted on {REPORT_POINTS}), from the worst-case map's deepest valley and "
              f"the Wah-Wah optimum, {time.perf_counter() - start:.1f} s:")
        print(robust_table(panel, row, robust, settings["robust_MHz"]))
    if args.family == "optimal":
        design_optimal(args, run, panel, row, grid, Am, keys, robust)
    if args.csv:
        write_table(args.csv, pd.DataFrame([row]),
                    {**keys, "device": args.device, "device_name": device.name, "landscape": land,
                     "pulses": {k: v for k, v in run["pulses"].items() if k != "table"},
                     "numerics": run["numerics"], "config": list(args.config or [])})
        print(f"  wrote {args.csv}")
    return 0


def design_optimal(args, run: dict, panel, row: dict, grid: dict, Am: np.ndarray, keys: dict,
                   robust: dict | None) -> None:
    """Optimise the sine-series pulse from DRAG and the Wah-Wah optimum; print all of them as played (and write
    the optimal pulse's samples to --waveform). With ``robust`` (the robust Wah-Wah point of
    :func:`wahwah.control.optima.robust_optimum`) also the robust optimal pulse, from the nominal one, the
    robust Wah-Wah pulse and DRAG (no random starts); it is the one written."""
    rate, settings = run["pulses"]["sample_rate_GSps"], run["optimal"]
    width = settings["robust_MHz"]
    zero = int(np.argmin(np.abs(Am)))
    seeds = {"DRAG": (panel.shape(0.0, 0.0, row["beta_ns_drag"]), grid["A_theta_MHz"][zero, 0] / MHZ_PER_RAD_NS),
             "Wah-Wah": (panel.shape(row["Am_opt"], row["fm_MHz_opt"], row["beta_ns_opt"]),
                         row["A_theta_MHz_opt"] / MHZ_PER_RAD_NS)}
    start = time.perf_counter()
    runs = {"optimal": optimise_optimal(panel, {**settings, "robust_MHz": 0.0}, seeds, rate)}
    pulses = dict(seeds)
    if robust is not None:
        pulses["Wah-Wah robust"] = (panel.shape(robust["Am"], robust["fm_MHz"], robust["beta_ns"]),
                                    robust["A_theta_MHz"] / MHZ_PER_RAD_NS)
        runs["optimal robust"] = optimise_optimal(panel, {**settings, "random_starts": 0}, {
            "optimal": (runs["optimal"].pulse, 1.0), "Wah-Wah robust": pulses["Wah-Wah robust"],
            "DRAG": seeds["DRAG"]}, rate)
    elapsed = time.perf_counter() - start
    pulses.update({name: (best.pulse, 1.0) for name, best in runs.items()})
    waves = {name: played(p, a, rate)[0] for name, (p, a) in pulses.items()}
    numbers = {name: {**quality(panel, HeldSamples.from_waveform(w, rate), 1.0, rate, width), "peak": peak_MHz(w)}
               for name, w in waves.items()}  # from the samples, as played
    smooth = {name: quality(panel, p, a) for name, (p, a) in pulses.items()}
    worst = f"{f'worst +-{width:g}':>13}" if robust is not None else ""
    print(f"  as played (zero-order hold at {rate:g} GS/s) | continuous envelope:")
    print(f"  {'':<16}{'max_phi P2b':>13}{'gate error':>13}{'peak (MHz)':>12}{worst} |{'max_phi P2b':>13}"
          f"{'gate error':>13}")
    for name in waves:
        p, c = numbers[name], smooth[name]
        worst = f"{p['worst_P2b']:>13.3e}" if robust is not None else ""
        print(f"  {name:<16}{p['max_P2b']:>13.3e}{p['gate_error']:>13.3e}{p['peak']:>12.2f}{worst} |"
              f"{c['max_P2b']:>13.3e}{c['gate_error']:>13.3e}")
    for name, best in runs.items():
        starts = ", ".join(f"{r['start']} {r['objective']:.2f}" for r in best.starts)
        print(f"  {name}: {settings['basis']} sine terms per quadrature, bound {settings['max_amplitude_MHz']:g} MHz"
              + (f", worst case over {settings['robust_points']} delta offsets" if name != "optimal" else "")
              + f"; log objective by start: {starts}")
    print(f"  optimal pulses: {elapsed:.1f} s")
    if args.waveform:
        name = next(reversed(runs))
        best = runs[name]
        wave = waveform_table(best, keys["bias_point"], keys["tg_ns"], keys["theta"])
        write_table(args.waveform, wave, {**keys, "device": args.device, "optimal": settings, "sample_rate_GSps": rate,
                                          "max_P2b": numbers[name]["max_P2b"],
                                          "gate_error": numbers[name]["gate_error"],
                                          "worst_P2b": numbers[name]["worst_P2b"],
                                          "peak_MHz": numbers[name]["peak"], "config": list(args.config or [])})
        print(f"  wrote {args.waveform}")


# --- speed-limit ------------------------------------------------------------------------------


def cmd_speed_limit(args) -> int:
    """Shortest t_g of DRAG, Wah-Wah and the optimal pulse at one bias point's delta (the beyond stage's bound)."""
    files = list(args.config or [])
    try:
        threshold = check_threshold(args.threshold, "command line (--threshold)")
        cfg = minimal_config(args, files)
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
        print(f"invalid configuration: {exc}", file=sys.stderr)
        return 1
    delta = device.delta_MHz()
    tg = settings["tg_ns"]
    print(f"{device.name}, bias point {args.bias_point}: delta/2pi = {delta:+.1f} MHz, 2pi/|delta| = "
          f"{speed_limit_ns(delta):.2f} ns; threshold {threshold:g} (max_phi P2b and gate error); t_g {tg['min']:g} to "
          f"{tg['max']:g} ns in steps of {tg['step']:g} ns")
    start = time.perf_counter()
    rows = bound(device, [delta], settings, pulse_settings(run["pulses"]), run["numerics"],
                 probe_settings(run["landscape"]), optimal, rate)
    print(f"  {'theta':<6}{'family':<9}{'shortest t_g (ns)':>19}{'max_phi P2b':>13}{'gate error':>13}"
          f"{'peak (MHz)':>12}")
    for r in rows:
        print(f"  {r['theta']:<6}{r['family']:<9}{_fmt(r['tg_min_ns'], 'g'):>19}{_fmt(r['max_P2b'], '.2e'):>13}"
              f"{_fmt(r['gate_error'], '.2e'):>13}{_fmt(r['peak_MHz'], '.1f'):>12}")
    print(f"  -: none up to {tg['max']:g} ns. DRAG and Wah-Wah: continuous envelope; optimal: as played (zero-order "
          f"hold at {rate:g} GS/s, bound {optimal['max_amplitude_MHz']:g} MHz); {time.perf_counter() - start:.1f} s")
    return 0


# --- chip -------------------------------------------------------------------------------------


def chip_settings(args) -> tuple[dict, Device]:
    """(the stage's settings, :func:`wahwah.experiments.chip.settings_of`, resolved device) of a `chip` call: a
    minimal run config with the --config files on top, schema-validated, chip.tg_ns and the bias point from the
    command line, chip.design cross-checked; the device file checked as a device."""
    files = list(args.config or [])
    keys = {("chip", "tg_ns"): "--tg", ("chip", "bias_point"): "--bias-point",
            ("chip", "collisions", "thetas"): "--theta"}

    def where(parts: list) -> str:
        for key, option in keys.items():
            if tuple(parts[: len(key)]) == key and getattr(args, option[2:].replace("-", "_")) is not None:
                return f"command line ({option})"
        return file_setting(parts, files, "<schema defaults>")

    merged = _read_merged(files)
    chip = merged.get("chip", {})
    bias = args.bias_point if args.bias_point is not None else chip.get("bias_point", 1)
    cfg = minimal_config(argparse.Namespace(device=args.device, bias_point=bias), files)
    cfg["gate_times_ns"] = [1.0]  # required by the schema; not used here (chip.tg_ns is)
    collisions = {**chip.get("collisions", {}), **({"thetas": [args.theta]} if args.theta else {})}
    cfg["chip"] = {**chip, "device": args.device, "bias_point": bias, "tg_ns": args.tg, "collisions": collisions}
    run = validate(cfg, "config", "<schema defaults>", locate=where)
    check_chip_design(run["chip"], lambda parts, message: _fail(where(parts), parts, message))
    rate, K = run["pulses"]["sample_rate_GSps"], run["optimal"]["basis"]
    samples = args.tg * rate
    if abs(samples - round(samples)) > 1e-9 or K > round(samples):
        raise ConfigError(f"command line (--tg): key 'chip.tg_ns': t_g = {args.tg:g} ns is {samples:g} samples at "
                          f"pulses.sample_rate_GSps = {rate:g} (the optimal pulse is played there); allowed: a whole "
                          f"number of samples >= optimal.basis = {K}")
    raw = load_device_file(args.device)  # as the workflow: the chip's device file without overrides
    known = sorted(int(k) for k in raw["bias_points"])
    if bias not in known:
        raise ConfigError(f"{where(['chip', 'bias_point'])}: key 'chip.bias_point': bias point {bias} is not in "
                          f"{args.device}; allowed: {known}")
    return settings_of(run), resolve(raw, bias, args.device)


def _fail(source: str, parts: list, message: str):
    raise ConfigError(f"{source}: key '{key_path(parts)}': {message}")


def cmd_chip(args) -> int:
    """Collision map of a chip at one t_g: per drive the endangered neighbours and each design's leakage."""
    try:
        settings, device = chip_settings(args)
    except ConfigError as exc:
        print(f"invalid configuration: {exc}", file=sys.stderr)
        return 1
    coll = settings["collisions"]
    print(f"{device.name}, bias point {device.bias_point}: t_g = {settings['tg_ns']:g} ns, "
          f"{settings['numerics']['levels']} levels; endangered: DRAG's max_phi P2 > {coll['endangered_P2']:g}; "
          f"neighbours within {coll['window_MHz']:g} MHz of a carrier")
    start = time.perf_counter()
    table, designs = collision_map(device, settings)
    elapsed = time.perf_counter() - start
    for drive in dict.fromkeys(table.drive):
        print(f"drive {drive} (carrier {device.carrier_GHz(drive):.4f} GHz):")
        near = table[(table.drive == drive) & (table.design == "drag") & (table.theta == coll["thetas"][0])]
        for _, r in near.iterrows():
            marks = [f"{t} {r[f'delta_{t}_MHz']:+.0f} MHz ({r[f'speed_limit_{t}_ns']:.1f} ns)"
                     for t in ("01", "12") if r[f"in_window_{t}"]]
            if marks:
                print(f"  neighbour {r.spectator}: " + ", ".join(marks))
        for theta in coll["thetas"]:
            d = designs[(designs.drive == drive) & (designs.theta == theta)]
            endangered = d.endangered.iloc[0]
            print(f"  theta {theta}: endangered {endangered.replace('+', ', ') if endangered else 'none'}")
            sel = table[(table.drive == drive) & (table.theta == theta)]
            spectators = list(dict.fromkeys(sel.spectator))
            print(f"    {'design':<22}{'gate error':>11}" + "".join(f"{'P2 ' + s:>10}" for s in spectators)
                  + f"{'max spec. err':>14}")
            for _, row in d.iterrows():
                p2 = sel[sel.design == row.design].set_index("spectator").max_P2
                print(f"    {row.design + (' *' if row.recommended else ''):<22}{row.gate_error:>11.2e}"
                      + "".join(f"{p2[s]:>10.2e}" for s in spectators) + f"{row.max_spectator_error:>14.2e}")
            best = d[d.recommended].iloc[0]
            if best.max_spectator_error > settings["design"]["max_gate_error"]:
                print(f"    note: {best.design} leaves a spectator qubit error of {best.max_spectator_error:.1e} per "
                      f"pulse, above {settings['design']['max_gate_error']:g}")
    gains = multi_gains(designs)
    for _, g in gains.iterrows():
        print(f"drive {g.drive}, theta {g.theta} (endangered {g.endangered.replace('+', ', ')}): max over every "
              "spectator of max_phi P2: "
              f"Wah-Wah for the worst ({g.worst_neighbour}) {g.max_P2_worst_neighbour_wahwah:.2e}, multi-modulation "
              f"{g.max_P2_multi_wahwah:.2e} (gain {g.gain_multi_wahwah:.3g}), optimal {g.max_P2_optimal:.2e} "
              f"(gain {g.gain_optimal:.3g})")
    print("* recommended: least max over spectators of max(max_phi P2, qubit error) among designs with own gate "
          f"error <= {settings['design']['max_gate_error']:g}; {elapsed:.1f} s")
    if args.csv:
        write_table(args.csv, table, {"device": args.device, "device_name": device.name, "bias_point":
                                      device.bias_point, **{k: v for k, v in settings.items()},
                                      "config": list(args.config or [])})
        print(f"  wrote {args.csv}")
    return 0


# --- parser -----------------------------------------------------------------------------------


def _grid_size(text: str) -> int:
    n = int(text)
    if n < 3:
        raise argparse.ArgumentTypeError("must be >= 3")
    return n


def _device_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("device", metavar="DEVICE.yaml", help="device file (config/devices/*.yaml)")
    p.add_argument("--bias-point", type=int, required=True, metavar="N", help="bias point of the device file")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="wahwah",
        description="DRAG and Wah-Wah control of two frequency-crowded transmons (Vesterinen et al. 2014). "
                    "Frequencies f = omega/2pi; relative paths as in the workflow (run from the repository root).")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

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
    _device_arguments(p)
    p.add_argument("--tg", type=float, required=True, metavar="NS", help="gate time t_g (ns)")
    p.add_argument("--theta", choices=list(THETAS), required=True, help="rotation angle of the Q_a pulse")
    p.add_argument("--levels", type=int, default=None, metavar="D",
                   help="levels per transmon, 3-8 (default: numerics.levels of --config, else 4)")
    p.add_argument("--grid", type=_grid_size, default=DEFAULT_GRID, metavar="N",
                   help="A_m and f_m grid points each; odd, so that A_m = 0 is on the grid (default: %(default)s; the workflow: 41)")
    p.add_argument("--config", action="append", metavar="CONFIG.yaml",
                   help="run config file(s) whose landscape, pulses (sigma, edge offset, Table S3 rows), numerics "
                        "and device_overrides to use; repeat to deep-merge several (later wins)")
    p.add_argument("--csv", metavar="OUT.csv",
                   help="write the optimum as one row of the optima table (results/tables/wahwah_optima.csv "
                        "columns) and its settings to OUT.csv.json")
    p.add_argument("--family", choices=["wahwah", "optimal"], default="wahwah",
                   help="wahwah: the Wah-Wah optimum beside DRAG; optimal: also a sine-series pulse optimised as "
                        "played (config key optimal; config/README.md, 'Optimal pulses'), all three quoted from "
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
    p.add_argument("--waveform", metavar="OUT.csv",
                   help="with --family optimal: write its samples (results/waveforms/ columns, envelope "
                        "'optimal') to OUT.csv and its settings and numbers to OUT.csv.json")
    p.set_defaults(func=cmd_design)

    p = sub.add_parser(
        "speed-limit",
        help="shortest t_g of DRAG, Wah-Wah and optimal control at one bias point's delta",
        description="For each theta: the shortest gate time of the t_g grid (beyond.bound.tg_ns) at which DRAG "
                    "(every t_g), the optimised Wah-Wah pulse (speed_map's coarse grid and optimiser, bisected) and "
                    "the optimal sine-series pulse (as played, bisected below Wah-Wah's) keep max_phi P2b and the "
                    "gate error <= --threshold at the bias point's delta; the beyond stage's bound for one delta "
                    "(config/README.md, 'Speed-limit map').")
    _device_arguments(p)
    p.add_argument("--threshold", type=float, default=1e-3, metavar="X",
                   help="max_phi P2b and gate error must both be <= X, 0 < X < 1 (default: %(default)g)")
    p.add_argument("--theta", choices=list(THETAS), default=None, help="only this angle (default: beyond.bound.thetas)")
    p.add_argument("--config", action="append", metavar="CONFIG.yaml",
                   help="run config file(s) whose beyond.bound, speed_map, landscape, optimal, pulses and numerics "
                        "to use; repeat to deep-merge several (later wins)")
    p.set_defaults(func=cmd_speed_limit)

    p = sub.add_parser(
        "chip",
        help="collision map of a chip of N transmons: per drive the endangered neighbours, each design's leakage",
        description="For every drive (carrier = its transmon's f01) and every other transmon: the spectator's "
                    "transitions near the carrier (delta, speed limit 2pi/|delta|), and for DRAG, the Wah-Wah "
                    "designed for each endangered spectator alone, the multi-modulation Wah-Wah and the optimal "
                    "pulse designed for all endangered spectators together: the max over phi of each spectator's "
                    "P2 (the Fig. S3 probe), its qubit error, the drive's gate error, and the recommended design. "
                    "Settings: the run-config schema defaults (chip.collisions, chip.design, landscape, pulses, "
                    "numerics, optimal), unless --config gives others.")
    p.add_argument("device", metavar="DEVICE.yaml", help="the chip's device file (any number >= 2 of transmons)")
    p.add_argument("--tg", type=float, required=True, metavar="NS", help="gate time t_g (ns) of every pulse")
    p.add_argument("--bias-point", type=int, default=None, metavar="N", help="bias point (default: chip.bias_point)")
    p.add_argument("--theta", choices=list(THETAS), default=None,
                   help="only this angle (default: chip.collisions.thetas)")
    p.add_argument("--config", action="append", metavar="CONFIG.yaml",
                   help="run config file(s) to take the settings from; repeat to deep-merge several (later wins)")
    p.add_argument("--csv", metavar="OUT.csv", help="write the collision table (results/chip/collisions.csv's columns)")
    p.set_defaults(func=cmd_chip)

    p = sub.add_parser(
        "check",
        help="validate run config files and their device file as the workflow does; runs nothing",
        description="Deep-merge the files in order (as snakemake --configfile does: mappings merge, lists are "
                    "replaced), then validate them and the device file they name with the workflow's checks. "
                    "Prints OK or the error naming file and key (exit status 1). Nothing is run or written.")
    p.add_argument("configs", nargs="+", metavar="CONFIG.yaml",
                   help="run config files, lowest precedence first (typically config/config.yaml first)")
    p.set_defaults(func=cmd_check)

    p = sub.add_parser(
        "device",
        help="print a device's frequencies (GHz), delta (MHz), speed limit (ns) and couplings",
        description="For each bias point: f01 and f12 of both transmons (GHz), delta/2pi = f12_b - f01_a (MHz), "
                    "the speed limit 2pi/|delta| (ns) and the couplings lambda_1, lambda_2 of each drive carrier "
                    "to each transmon (relative; a drive without a table takes the Rabi ratios).")
    p.add_argument("device", metavar="DEVICE.yaml", help="device file (config/devices/*.yaml)")
    p.add_argument("--bias-point", type=int, default=None, metavar="N", help="only this bias point (default: all of them)")
    p.set_defaults(func=cmd_device)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
