"""``wahwah device``: a device's frequencies (GHz), delta (MHz), speed limit (ns) and drive couplings."""

from __future__ import annotations

from wahwah.cli.common import add_bias_point, add_device, refuse, speed_limit_ns
from wahwah.config.configtools import ConfigError
from wahwah.config.devicefile import load_device_file
from wahwah.physics.device import Device, resolve
from wahwah.report.device_summary import device_summary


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


def run(args) -> int:
    try:
        raw = load_device_file(args.device)
        points = [args.bias_point] if args.bias_point is not None else sorted(int(k) for k in raw["bias_points"])
        devices = [resolve(raw, b, args.device) for b in points]
    except ConfigError as exc:
        return refuse(exc, "device")
    print("\n".join(describe(d) for d in devices))
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "device",
        help="print a device's frequencies (GHz), delta (MHz), speed limit (ns) and couplings",
        description="For each bias point: f01 and f12 of both transmons (GHz), delta/2pi = f12_b - f01_a (MHz), "
                    "the speed limit 2pi/|delta| (ns) and the couplings lambda_1, lambda_2 of each drive carrier "
                    "to each transmon (relative; a drive without a table takes the Rabi ratios).")
    add_device(p)
    add_bias_point(p, "only this bias point (default: all of them)")
    p.set_defaults(func=run)
