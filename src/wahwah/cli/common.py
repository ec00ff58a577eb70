"""What the commands share: their arguments (device, bias point, t_g, theta, config files, threshold), the
merged config files, the minimal run config of one device and bias point, number formats and error lines."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from wahwah.config.configtools import ConfigError, deep_merge, load_yaml
from wahwah.physics.pulses import THETAS


# --- arguments --------------------------------------------------------------------------------


def add_device(p: argparse.ArgumentParser, help: str = "device file (config/devices/*.yaml)") -> None:
    """The DEVICE.yaml positional."""
    p.add_argument("device", metavar="DEVICE.yaml", help=help)


def add_bias_point(p: argparse.ArgumentParser, default_help: str | None = None) -> None:
    """--bias-point N: required, or optional (default None) with ``default_help``."""
    if default_help is None:
        p.add_argument("--bias-point", type=int, required=True, metavar="N", help="bias point of the device file")
    else:
        p.add_argument("--bias-point", type=int, default=None, metavar="N", help=default_help)


def add_tg(p: argparse.ArgumentParser, help: str = "gate time t_g (ns)") -> None:
    p.add_argument("--tg", type=float, required=True, metavar="NS", help=help)


def add_theta(p: argparse.ArgumentParser, help: str, required: bool = False) -> None:
    """--theta, one of the rotation angles (pi, pi/2); optional (default None) unless ``required``."""
    if required:
        p.add_argument("--theta", choices=list(THETAS), required=True, help=help)
    else:
        p.add_argument("--theta", choices=list(THETAS), default=None, help=help)


def add_config(p: argparse.ArgumentParser, what: str) -> None:
    """--config CONFIG.yaml, repeatable: run config file(s) ``what``; deep-merged in order."""
    p.add_argument("--config", action="append", metavar="CONFIG.yaml",
                   help=f"run config file(s) {what}; repeat to deep-merge several (later wins)")


def add_threshold(p: argparse.ArgumentParser) -> None:
    p.add_argument("--threshold", type=float, default=1e-3, metavar="X",
                   help="max_phi P2b and gate error must both be <= X, 0 < X < 1 (default: %(default)g)")


# --- settings ---------------------------------------------------------------------------------


def read_merged(files: list[str]) -> dict:
    """The YAML files deep-merged in order (later ones win; mappings merge, lists are replaced)."""
    merged: dict = {}
    for path in files:
        merged = deep_merge(merged, load_yaml(path, "config file"))
    return merged


def minimal_config(device: str, bias_point: int, files: list[str]) -> dict:
    """A run config of the device and one bias point (no Table S3 rows) with the config ``files`` merged on top."""
    cfg = deep_merge({"pulses": {"table": []}, "calibration": {}, "numerics": {}, "stroboscopic": {}},
                     read_merged(files))
    cfg.update(device=device, bias_points=[bias_point])
    return cfg


def fail(source: str, key: str, message: str):
    """Raise the one-line ConfigError ``source: key 'key': message``."""
    raise ConfigError(f"{source}: key '{key}': {message}")


def refuse(exc: ConfigError, what: str = "configuration") -> int:
    """Print ``invalid <what>: <exc>`` to stderr; the exit status 1."""
    print(f"invalid {what}: {exc}", file=sys.stderr)
    return 1


# --- output -----------------------------------------------------------------------------------


def speed_limit_ns(delta_MHz: float) -> float:
    """2 pi / |delta| in ns for delta / 2pi in MHz."""
    return 1e3 / abs(delta_MHz) if delta_MHz else float("inf")


def fmt(value, spec: str = ".4g") -> str:
    """``value`` formatted by ``spec``; '-' for None, NaN and inf."""
    try:
        return "-" if value is None or not np.isfinite(value) else format(value, spec)
    except TypeError:
        return str(value)


def columns_table(columns: dict, labels: list, specs: list) -> str:
    """A table of one column per pulse (name -> values) and one row per label, values formatted by spec."""
    lines = [f"  {'':<17}" + "".join(f"{name:>13}" for name in columns)]
    for i, (label, spec) in enumerate(zip(labels, specs)):
        lines.append(f"  {label:<17}" + "".join(f"{fmt(col[i], spec):>13}" for col in columns.values()))
    return "\n".join(lines)
