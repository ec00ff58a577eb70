"""``wahwah calibrate``: fit a chip's uncertain parameters to its measurement files, as the inference stage does.

Parses and formats only: the problem is :func:`wahwah.analysis.calibrate.problem_from_measurements`, the fit
:func:`wahwah.analysis.calibrate.fit_posterior` (the function rule ``inference_fit`` calls).
"""

from __future__ import annotations

import math

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from wahwah.analysis.calibrate import (calibrated_device_text, fit_posterior, measurement_config, posterior_table,
                                       predicted, problem_from_measurements, profile_table, samples_table,
                                       variant_fits, variants_table)
from wahwah.analysis.model_comparison import SWITCHES
from wahwah.cli.common import add_config, add_device, minimal_config, read_merged, refuse
from wahwah.config.configtools import ConfigError, file_setting, validate
from wahwah.config.devicefile import load_device_file
from wahwah.config.measurements import KINDS, read_measurements
from wahwah.io import atomic_path, write_json, write_table
from wahwah.physics.parameters import EXTENSION_PARAMETERS, PARAMETERS, supplement_values

# what --parameters fits: the couplings of the product model (an extension's parameter, e.g. the bus J, stays
# unconstrained by its observables: --extension fits it on the observables that see it)
FITTABLE = sorted(set(PARAMETERS) - set(EXTENSION_PARAMETERS))
# what --extension fits: each switch's parameter (wahwah.analysis.model_comparison.SWITCHES) -> the switch
EXTENSIONS = {name: switch for switch, (name, _) in SWITCHES.items()}


def _specs(texts, option: str, allowed) -> tuple[list[dict], dict]:
    """([{name, width}], {name: centre}) of ``NAME:WIDTH[:CENTRE]`` arguments of ``option``, NAME in ``allowed``."""
    out, centres = [], {}
    for text in texts:
        parts = text.split(":")
        if parts[0] in EXTENSIONS and option == "--parameters":
            raise ConfigError(f"command line (--parameters): '{text}' is a device extension's parameter, which the "
                              f"product model's observables are blind to; allowed: --extension {parts[0]}:WIDTH[:CENTRE] "
                              "(fitted on the coupled pair's observables beside the product model)")
        if parts[0] not in allowed or len(parts) not in (2, 3):
            raise ConfigError(f"command line ({option}): '{text}'; allowed: NAME:WIDTH[:CENTRE] with NAME in "
                              f"{sorted(allowed)}")
        try:
            values = [float(v) for v in parts[1:]]
        except ValueError:
            raise ConfigError(f"command line ({option}): '{text}': WIDTH and CENTRE must be numbers") from None
        if not values[0] > 0:
            raise ConfigError(f"command line ({option}): '{text}': the width (1 prior sd) must be > 0")
        if any(p["name"] == parts[0] for p in out):
            raise ConfigError(f"command line ({option}): '{parts[0]}' is given twice; allowed: once")
        out.append({"name": parts[0], "width": values[0]})
        if len(values) == 2:
            centres[parts[0]] = values[1]
    return out, centres


def parse_parameters(texts, default: list[dict]) -> tuple[list[dict], dict]:
    """([{name, width}], {name: centre}) of ``NAME:WIDTH[:CENTRE]`` arguments (default: the config's list)."""
    if not texts:
        if not default:
            raise ConfigError("command line (--parameters): none given and the --config files list no "
                              f"inference.parameters; allowed: NAME:WIDTH[:CENTRE] with NAME in {FITTABLE}")
        return default, {}
    return _specs(texts, "--parameters", FITTABLE)


def parse_extensions(texts, raw: dict) -> list[dict]:
    """Model-comparison variants {name, switch, centre, width} of ``--extension NAME:WIDTH[:CENTRE]`` arguments
    (centre: the device file's value, 0 when it has none)."""
    specs, centres = _specs(texts or [], "--extension", EXTENSIONS)
    out = [{"name": EXTENSIONS[p["name"]], "switch": EXTENSIONS[p["name"]], "width": p["width"],
            "centre": centres.get(p["name"], supplement_values(raw, [p["name"]])[p["name"]])} for p in specs]
    for p, v in zip(specs, out):
        if not math.isfinite(v["centre"]):  # the line's log10 bandwidth of a device without a line
            raise ConfigError(f"command line (--extension): {p['name']} has no centre (the device has none); "
                              f"allowed: NAME:WIDTH:CENTRE with a finite CENTRE")
    return out


def settings(args) -> tuple[dict, dict, object, list, dict, list]:
    """(run config of the calibration, device mapping, measurements, parameters, centres, extension variants);
    raise ConfigError."""
    files = list(args.config or [])
    merged = read_merged(files)
    where = lambda parts: file_setting(parts, files, "<schema defaults>")  # noqa: E731
    raw = load_device_file(args.device, merged.get("device_overrides", {}), where(["device_overrides"]))
    m = read_measurements(args.measurements, raw, hold_out=tuple(args.hold_out or ()))
    cfg = minimal_config(args.device, 1, files)
    times = sorted({float(k[1]) for k in m.pulses} | ({m.strobe["tg_ns"]} if m.strobe else set()))
    cfg.update(bias_points=sorted(int(b) for b in raw["bias_points"]), gate_times_ns=times or [16.0])
    run = validate(cfg, "config", "<schema defaults>", locate=where)
    if not m.observations():
        raise ConfigError(f"{args.measurements[0]}: no row is left to fit (held out: {sorted(set(args.hold_out))}); "
                          "allowed: at least one fit row")
    if not m.strobe:
        raise ConfigError(f"{args.measurements[0]}: no strobe or phase row: the model needs the strobe bias point "
                          "and t_g; allowed: files with at least one")
    params, centres = parse_parameters(args.parameters, run["inference"]["parameters"])
    extensions = parse_extensions(args.extension, raw)
    return measurement_config(run, m, params), raw, m, params, centres, extensions


def variant_lines(fits: list[dict]) -> list[str]:
    """The variants' printout: each model's chi2, log-evidence and its extension's posterior; the inflations."""
    base = next(f for f in fits if f["variant"] == "calibrated")
    lines = ["model variants (Laplace log-evidence of the fit rows; the higher wins, a difference of 1 is a factor "
             "e in the odds, > 3 is strong):",
             f"  {'model':<16}{'parameters':>11}{'chi2':>10}{'log Z':>10}{'log Z - product':>18}"]
    for f in fits:
        if f["inflation"]:
            continue
        lines.append(f"  {('product' if f is base else f['variant']):<16}{f['n_parameters']:>11d}"
                     f"{f['chi2_fitted']:>10.2f}{f['log_evidence']:>10.2f}{f['log_evidence'] - base['log_evidence']:>+18.2f}")
        for n, m, s in list(zip(f["parameters"], f["mean"], f["sd"]))[len(base["parameters"]):]:
            lines.append(f"      {n} = {m:.4g} +- {s:.3g} (posterior; the couplings with it: variants.csv)")
    for f in fits:
        if not f["inflation"]:
            continue
        lines.append("model discrepancy: the inflation s_g of each kind's uncertainties the fit needs "
                     "(half-normal prior on log s_g; > 1: the model cannot explain that kind at its quoted sigmas):")
        for g, v in f["inflation"].items():
            verdict = "> 1: the model misses this kind" if v["log_s"] > 2 * v["log_s_sd"] else "consistent with 1"
            lines.append(f"  {g:<10} s = {v['s']:.3f} (log s = {v['log_s']:.3f} +- {v['log_s_sd']:.3f}; "
                         f"chi2 {f['chi2_by_group'][g]:.2f} at the discrepancy fit's mean): {verdict}")
    return lines


def predictions_frame(post: dict, m, held: dict) -> pd.DataFrame:
    """Fit rows (value, model at the prior centre and posterior mean, pull, 68 % interval) and held-out rows."""
    draws = post["spread"]["draws"]
    rows = []
    for o in post["observations"]:
        vals = np.array([d[o["name"]] for d in draws])
        rows.append({"quantity": o["name"], "role": "fit", "value": o["value"], "uncertainty": o["sigma"],
                     "prior_centre_model": o["supplement"], "calibrated": o["calibrated"],
                     "ci68_low": np.percentile(vals, 16), "ci68_high": np.percentile(vals, 84),
                     "pull": o["pull_calibrated"], "source": o["source"]})
    for r in m.held_out():
        h = held.get(r["name"])
        value = h["value"] if h else np.nan
        rows.append({"quantity": r["name"], "role": "held_out", "value": r["value"], "uncertainty": r["sigma"],
                     "prior_centre_model": np.nan, "calibrated": value, "ci68_low": h["low"] if h else np.nan,
                     "ci68_high": h["high"] if h else np.nan, "pull": (value - r["value"]) / r["sigma"],
                     "source": r["source"]})
    return pd.DataFrame(rows)


def posterior_lines(post: dict) -> list[str]:
    lines = [f"  {'parameter':<24}{'prior':>20}{'posterior (Laplace)':>24}{'importance':>22}"]
    for j, n in enumerate(post["parameters"]):
        lines.append(f"  {n:<24}{post['prior_centre'][j]:>11.4g} +- {post['prior_width'][j]:<6.3g}"
                     f"{post['posterior_mean'][j]:>14.5g} +- {post['posterior_sd'][j]:<7.3g}"
                     f"{post['importance']['mean'][j]:>12.5g} +- {post['importance']['sd'][j]:<7.3g}")
    return lines


def run(args) -> int:
    start = time.perf_counter()
    try:
        cfg, raw, m, params, centres, extensions = settings(args)
        problem = problem_from_measurements(cfg, raw, centres)
    except ConfigError as exc:
        return refuse(exc, "calibration input")
    out = Path(args.out or Path("results") / "calibrate" / Path(args.device).stem)
    fits = cfg["inference"]["fit"]
    print(f"[1/5] {raw['name']}: {len(problem.observations)} measurements to fit from {len(args.measurements)} "
          f"file(s), {len(m.held_out())} held out; {len(problem.names)} parameters "
          f"({', '.join(problem.names)}); strobe bias point {cfg['stroboscopic']['bias_point']}, "
          f"t_g = {cfg['stroboscopic']['tg_ns']:g} ns", flush=True)
    measured = [f for f, side in m.sidecars.items() if side["populations"] == "measured"]
    if measured:
        print(f"      note: {', '.join(measured)} say populations: measured; calibrate takes them as SPAM-corrected "
              "(the workflow's inference stage applies the simulated readout chain)", flush=True)
    print(f"[2/5] fit: {fits['sobol_points']} Sobol points within +-{fits['box']:g} prior widths, {fits['starts']} "
          f"local fits, {fits['importance_draws']} importance draws, {args.threads} process(es)", flush=True)
    result, post = fit_posterior(problem, cfg["inference"], args.threads, log=lambda s: print("      " + s, flush=True))
    print(f"[3/5] predictions of {len(m.held_out())} held-out measurement(s)", flush=True)
    held = predicted(problem, post, [r["name"] for r in m.held_out() if r["kind"] not in ("rb",)])
    table = predictions_frame(post, m, held)
    models = []
    if extensions or args.discrepancy:
        kinds = {r["name"]: r["kind"] for r in m.rows if r["role"] == "fit"}
        names = [v["name"] for v in extensions] + (["discrepancy by kind"] if args.discrepancy else [])
        print(f"[3b/5] model variants: {', '.join(names)} (each warm-started at the product fit)", flush=True)
        models = variant_fits(problem, post, cfg["inference"], extensions, kinds if args.discrepancy else None,
                              log=lambda s: print("      " + s, flush=True))
    print(f"posterior ({time.perf_counter() - start:.0f} s; chi2 {post['chi2_observations']:.2f} for "
          f"{post['n_observations']} measurements, importance ESS {post['importance']['ess']:.1f} of "
          f"{post['importance']['draws']}):")
    print("\n".join(posterior_lines(post)))
    fit_rows = table[table.role == "fit"].assign(size=lambda d: d.pull.abs()).sort_values("size", ascending=False)
    print("worst pulls (posterior mean - measured) / uncertainty:")
    for r in fit_rows.head(args.worst).itertuples():
        print(f"  {r.quantity:<32} measured {r.value:.4g} +- {r.uncertainty:.3g}, calibrated {r.calibrated:.4g} "
              f"({r.pull:+.2f} sd)")
    for r in table[table.role == "held_out"].itertuples():
        print(f"  held out {r.quantity:<23} measured {r.value:.4g} +- {r.uncertainty:.3g}, predicted "
              + (f"{r.calibrated:.4g} [{r.ci68_low:.4g}, {r.ci68_high:.4g}] ({r.pull:+.2f} sd)"
                 if np.isfinite(r.calibrated) else "- (RB: the workflow's predictive stage)"))
    if models:
        print("\n".join(variant_lines(models)))
    meta = {"device": args.device, "measurements": list(args.measurements), "hold_out": list(args.hold_out or []),
            "parameters": params, "centres": centres, "fit": cfg["inference"]["fit"], "config": list(args.config or []),
            "extensions": extensions, "discrepancy": bool(args.discrepancy)}
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "posterior.json", post)
    write_table(out / "inference.csv", posterior_table(post), meta)
    write_table(out / "samples.csv", samples_table(problem, result), meta)
    write_table(out / "predictions.csv", table, meta)
    device_file = out / f"{raw['name']}_calibrated.yaml"
    with atomic_path(device_file) as tmp:
        tmp.write_text(calibrated_device_text(raw, post, str(out / "inference.csv"),
                                              f"Written by wahwah calibrate from {', '.join(args.measurements)}."))
    written = ["posterior.json", "inference.csv", "samples.csv", "predictions.csv", device_file.name]
    if models:
        write_json(out / "variants.json", models)
        write_table(out / "variants.csv", variants_table(models), meta)
        written += ["variants.json", "variants.csv"]
    for f in models:
        if f.get("switch"):  # the extension's posterior mean (couplings and its parameter) as a device file
            path = out / f"{raw['name']}_calibrated_{f['variant']}.yaml"
            with atomic_path(path) as tmp:
                tmp.write_text(calibrated_device_text(raw, {"parameters": f["parameters"], "posterior_mean": f["mean"]},
                                                      str(out / "variants.csv"),
                                                      f"Written by wahwah calibrate --extension from "
                                                      f"{', '.join(args.measurements)}."))
            written.append(path.name)
    if args.figures:
        prof = {**cfg["inference"]["profile"]}
        if prof["parameter"] not in problem.names:
            prof["parameter"] = problem.names[0]
        print(f"[4/5] likelihood profile along {prof['parameter']} ({prof['points']} points and the posterior "
              f"mean +- 1, 2 sd, the others re-fitted)", flush=True)
        write_table(out / "profile.csv", profile_table(problem, post, prof, log=lambda s: print("      " + s,
                                                                                                flush=True)), meta)
        print("[5/5] figures inference, predictions", flush=True)
        subprocess.run([sys.executable, "-m", "wahwah.figures.calibrate", str(out)], check=True, capture_output=True)
        written += ["profile.csv", "inference.{pdf,png}", "predictions.{pdf,png}", "*_figure.csv"]
    print(f"wrote {out}/: {', '.join(written)} ({time.perf_counter() - start:.0f} s)")
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "calibrate",
        help="fit a chip's uncertain couplings to its measurement files; write the calibrated device file",
        description="Fit the parameters (priors: the device file's values, or CENTRE, with 1-sd WIDTH) to the "
                    "measurement files (docs/modelling/measurements.md) with the inference stage's fit (global "
                    "Sobol stage, local least squares, Laplace posterior checked by importance sampling); "
                    "populations are taken as SPAM-corrected. Prints the posterior and the worst pulls, predicts "
                    "the held-out rows, and writes posterior.json, inference.csv, samples.csv, predictions.csv, "
                    "the calibrated device file, profile.csv and the figures inference and predictions to --out. Fit settings: inference.fit of --config (default: the "
                    "schema's = config/config.yaml's). Nothing is written when an input is bad.")
    add_device(p, "the chip's device file (config/devices/*.yaml): the prior centres")
    p.add_argument("measurements", nargs="+", metavar="MEASUREMENTS.csv",
                   help="measurement files (CSV with a <stem>.yaml sidecar)")
    p.add_argument("--parameters", nargs="+", metavar="NAME:WIDTH[:CENTRE]",
                   help=f"parameters to fit, of {FITTABLE} (default: inference.parameters of --config)")
    p.add_argument("--hold-out", action="append", default=[], metavar="KIND", choices=sorted(KINDS),
                   help="keep the rows of KIND out of the fit and predict them (repeatable; rb is always held out)")
    p.add_argument("--extension", nargs="+", metavar="NAME:WIDTH[:CENTRE]",
                   help=f"also fit the model variant with a device extension, of {sorted(EXTENSIONS)} (the bus exchange "
                        "J, MHz), with the couplings on the coupled pair's observables; prints its posterior and Laplace "
                        "log-evidence beside the product model's, writes variants.csv and <device>_calibrated_<switch>.yaml "
                        "(prior centre: the device file's value, default 0)")
    p.add_argument("--discrepancy", action="store_true",
                   help="also fit the model-discrepancy variant: one inflation s_g of the uncertainties per measurement "
                        "kind (half-normal prior on log s_g, scale inference.loo.discrepancy.prior_sd_log); prints s_g")
    p.add_argument("--out", metavar="DIR", help="output folder (default: results/calibrate/<device file stem>)")
    p.add_argument("--threads", type=int, default=2, metavar="N", help="processes of the fit (default: %(default)s)")
    p.add_argument("--no-figures", dest="figures", action="store_false",
                   help="skip the likelihood profile (inference.profile) and the figures inference and predictions")
    p.add_argument("--worst", type=int, default=5, metavar="N", help="worst pulls to print (default: %(default)s)")
    add_config(p, "whose inference.fit, numerics, landscape, stroboscopic and pulses to use")
    p.set_defaults(func=run)
