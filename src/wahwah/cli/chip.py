"""``wahwah chip``: the collision map of a chip of N transmons at one t_g
(:func:`wahwah.experiments.chip.collision_map`): per drive the endangered neighbours and each design's leakage."""

from __future__ import annotations

import time

from wahwah.cli.common import (add_bias_point, add_config, add_device, add_tg, add_theta, fail, minimal_config,
                               read_merged, refuse)
from wahwah.config.configtools import ConfigError, file_setting, key_path, validate
from wahwah.config.devicefile import load_device_file
from wahwah.config.runconfig import check_chip_design
from wahwah.experiments.chip import collision_map, multi_gains, settings_of
from wahwah.io import write_table
from wahwah.physics.device import Device, resolve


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

    merged = read_merged(files)
    chip = merged.get("chip", {})
    bias = args.bias_point if args.bias_point is not None else chip.get("bias_point", 1)
    cfg = minimal_config(args.device, bias, files)
    cfg["gate_times_ns"] = [1.0]  # required by the schema; not used here (chip.tg_ns is)
    collisions = {**chip.get("collisions", {}), **({"thetas": [args.theta]} if args.theta else {})}
    cfg["chip"] = {**chip, "device": args.device, "bias_point": bias, "tg_ns": args.tg, "collisions": collisions}
    run = validate(cfg, "config", "<schema defaults>", locate=where)
    check_chip_design(run["chip"], lambda parts, message: fail(where(parts), key_path(parts), message))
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


def run(args) -> int:
    """Collision map of a chip at one t_g: per drive the endangered neighbours and each design's leakage."""
    try:
        settings, device = chip_settings(args)
    except ConfigError as exc:
        return refuse(exc)
    coll = settings["collisions"]
    print(f"{device.name}, bias point {device.bias_point}: t_g = {settings['tg_ns']:g} ns, "
          f"{settings['numerics']['levels']} levels; endangered: DRAG's max_phi P2 > {coll['endangered_P2']:g}; "
          f"neighbours within {coll['window_MHz']:g} MHz of a carrier", flush=True)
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


def add_parser(sub) -> None:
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
    add_device(p, "the chip's device file (any number >= 2 of transmons)")
    add_tg(p, "gate time t_g (ns) of every pulse")
    add_bias_point(p, "bias point (default: chip.bias_point)")
    add_theta(p, "only this angle (default: chip.collisions.thetas)")
    add_config(p, "to take the settings from")
    p.add_argument("--csv", metavar="OUT.csv", help="write the collision table (results/chip/collisions.csv's columns)")
    p.set_defaults(func=run)
