"""Device files: read, merge overrides, validate (schema plus physical checks); raw mappings.

A device has two or more transmons on one feedline and one drive per transmon, named after
it; each drive's coupling table lists every transmon. The paper's stages simulate the pair
:data:`TRANSMONS`; the chip stage every transmon. The physics layer resolves a validated
mapping at one bias point (``wahwah.physics.device``).
"""

from __future__ import annotations

from pathlib import Path

from wahwah.config.configtools import ConfigError, deep_merge, load_yaml, validate

TRANSMONS = ("qa", "qb")  # the paper's pair: the transmons its stages simulate
RUN_CONFIG_KEYS = ("device", "gate_times_ns", "numerics")  # keys of a run config, never of a device file
RESERVED_SUFFIX = "12"  # "<k>12" names the carrier at transmon k's f12 (wahwah.physics.device.carrier_12)


def _fail(path: str, key: str, message: str):
    raise ConfigError(f"{path}: key '{key}': {message}")


def _check_structure(raw: dict, path: str) -> None:
    """Cross-references a schema cannot express: names, bias points, drives and their coupling tables."""
    names = list(raw["transmons"])
    for name in names:
        if name.endswith(RESERVED_SUFFIX):
            _fail(path, f"transmons.{name}", f"a name ending in '{RESERVED_SUFFIX}' is taken by the 1-2 carriers; "
                  "allowed: any other name")
    for bias, per in raw["bias_points"].items():
        for name in per:
            if name not in names:
                _fail(path, f"bias_points.{bias}.{name}", f"no transmon of that name; allowed: {names}")
    for drive, spec in raw["drives"].items():
        if drive not in names:
            _fail(path, f"drives.{drive}", f"a drive is named after the transmon whose f01 is its carrier; "
                  f"no transmon '{drive}'; allowed: {names}")
        table = spec.get("couplings")
        if table is None:
            continue
        for k in names:
            if k not in table:
                _fail(path, f"drives.{drive}.couplings.{k}", "missing: a coupling table lists every transmon "
                      f"(an absent coupling is not zero); allowed: [lambda_1, lambda_2, ...] for each of {names}, "
                      "or no table (the Rabi ratios)")
        for k in table:
            if k not in names:
                _fail(path, f"drives.{drive}.couplings.{k}", f"no transmon of that name; allowed: {names}")
    for name in names:
        if name not in raw["drives"]:
            _fail(path, f"drives.{name}", "missing: every transmon has a drive; allowed: {} (couplings from "
                  "the Rabi ratios) or {couplings: ...}")
    for drive, table in raw.get("extensions", {}).get("coupling_slopes_per_GHz", {}).items():
        key = f"extensions.coupling_slopes_per_GHz.{drive}"
        if drive not in raw["drives"]:
            _fail(path, key, f"no drive of that name; allowed: {list(raw['drives'])}")
        for k in table:
            if k not in names:
                _fail(path, f"{key}.{k}", f"no transmon of that name; allowed: {names}")


def _check_physics(raw: dict, path: str) -> None:
    """Checks a schema cannot express: T2 <= 2 T1 and each bias point complete."""
    for bias, per in raw["bias_points"].items():
        for name in raw["transmons"]:
            merged = deep_merge(raw["transmons"][name], per.get(name, {}))
            for key in ("f01_GHz", "anharmonicity_MHz"):
                if key not in merged:
                    raise ConfigError(
                        f"{path}: key 'bias_points.{bias}.{name}.{key}': missing; give it under "
                        f"transmons.{name} or bias_points.{bias}.{name}"
                    )
            coh = merged.get("coherence")
            if coh:
                for t2 in ("T2_ramsey_us", "T2_echo_us"):
                    if coh[t2] > 2 * coh["T1_us"]:
                        raise ConfigError(
                            f"{path}: key 'transmons.{name}.coherence.{t2}' (at bias point {bias}): "
                            f"{coh[t2]} us exceeds 2*T1_us = {2 * coh['T1_us']} us; allowed: T2 <= 2*T1"
                        )


def load_device_file(path: str | Path, overrides: dict | None = None, overrides_from: str = "") -> dict:
    """Read, merge ``overrides`` and validate a device file; return the raw mapping.

    ``overrides_from`` names the config file of the overrides, for error messages.
    """
    raw = deep_merge(load_yaml(path, "device file"), overrides or {})
    label = f"{path} (with device_overrides from {overrides_from})" if overrides else str(path)
    run_keys = [k for k in RUN_CONFIG_KEYS if k in raw]
    if run_keys:
        raise ConfigError(f"{label}: key '{run_keys[0]}': this is a run config, not a device file; allowed: a "
                          "device file (config/devices/*.yaml: name, transmons, bias_points, drives)")
    if not isinstance(raw.get("bias_points", {}), dict):
        _fail(label, "bias_points", f"got {type(raw['bias_points']).__name__}; expected a mapping of bias point "
              "numbers to per-transmon values")
    raw["bias_points"] = {str(k): v for k, v in (raw.get("bias_points") or {}).items()}
    raw = validate(raw, "device", label)
    _check_structure(raw, label)
    _check_physics(raw, label)
    return raw


def transmon_names(raw: dict) -> list[str]:
    """The transmons of a validated device mapping, in file order."""
    return list(raw["transmons"])
