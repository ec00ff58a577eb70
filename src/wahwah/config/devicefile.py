"""Device files: read, merge overrides, validate (schema plus physical checks); raw mappings.

The physics layer resolves a validated mapping at one bias point (``wahwah.physics.device``).
"""

from __future__ import annotations

from pathlib import Path

from wahwah.config.configtools import ConfigError, deep_merge, load_yaml, validate

TRANSMONS = ("qa", "qb")


def _check_physics(raw: dict, path: str) -> None:
    """Checks a schema cannot express: T2 <= 2 T1 and each bias point complete."""
    for bias, per in raw["bias_points"].items():
        for name in TRANSMONS:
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
    raw["bias_points"] = {str(k): v for k, v in (raw.get("bias_points") or {}).items()}
    raw = validate(raw, "device", label)
    _check_physics(raw, label)
    return raw
