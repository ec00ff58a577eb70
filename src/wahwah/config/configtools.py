"""Loading, merging and validating YAML configuration with errors that name file and key."""

from __future__ import annotations

import copy
from importlib import resources
from pathlib import Path
from typing import Any, Iterable

import jsonschema
import yaml


class ConfigError(ValueError):
    """Bad configuration: the message names the file, the key and what is allowed."""


def deep_merge(base: dict, update: dict) -> dict:
    """Return ``base`` updated by ``update``: dicts merge recursively, other values replace."""
    out = copy.deepcopy(base)
    for key, value in update.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


# libyaml's parser where PyYAML was built with it (ten times faster: the workflow reads its configs at every parse)
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _UniqueKeyLoader(_SAFE_LOADER):
    """A safe YAML loader that refuses a key given twice in one mapping (PyYAML keeps the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} appears twice in one mapping (line {key_node.start_mark.line + 1}); "
                    "allowed: each key once", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def load_yaml(path: str | Path, what: str = "file") -> dict:
    """Read a YAML mapping, raising ConfigError for a missing file, invalid YAML or a duplicate key."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: {what} does not exist")
    try:
        data = yaml.load(path.read_text(), Loader=_UniqueKeyLoader)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: must be a YAML mapping of keys to values")
    return data


def ordered_like(value: Any, reference: Any) -> Any:
    """``value`` with every mapping's keys in the order ``reference`` (a config file) gives them, the others after.

    Snakemake merges config files in an order of its own, and a rule reruns when the text of its params
    changes, key order included: a run whose override file only reorders a section (or leaves the values
    a rule reads unchanged) must not rerun that rule.
    """
    if isinstance(value, dict):
        ref = reference if isinstance(reference, dict) else {}
        keys = [k for k in ref if k in value] + [k for k in value if k not in ref]
        return {k: ordered_like(value[k], ref.get(k)) for k in keys}
    if isinstance(value, list):
        ref = reference if isinstance(reference, list) else []
        return [ordered_like(v, ref[i] if i < len(ref) else None) for i, v in enumerate(value)]
    return value


def load_schema(name: str) -> dict:
    """The packaged JSON schema ``name`` (``config`` or ``device``)."""
    text = resources.files("wahwah.config.schemas").joinpath(f"{name}.schema.yaml").read_text()
    return yaml.load(text, Loader=_SAFE_LOADER)


def key_path(parts: Iterable[Any]) -> str:
    """Dotted key path, list indices in brackets: ``pulses.table[3].Am``."""
    out = ""
    for part in parts:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<top level>"


def _describe(error: jsonschema.ValidationError) -> str:
    """What the schema allows at the failing key, in words."""
    schema, validator = error.schema, error.validator
    if validator == "additionalProperties":
        allowed = sorted(schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        return f"unknown key(s) {extra}; allowed keys: {allowed}"
    if validator == "required":
        return error.message
    if validator == "enum":
        return f"got {error.instance!r}; allowed values: {schema['enum']}"
    if validator == "type":
        return f"got {error.instance!r} of type {type(error.instance).__name__}; expected {schema['type']}"
    if validator in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        rel = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
        return f"got {error.instance!r}; must be {rel[validator]} {error.validator_value}"
    if validator in ("minItems", "minProperties"):
        return f"got {len(error.instance)} entr{'y' if len(error.instance) == 1 else 'ies'}; at least " \
               f"{error.validator_value} required ({schema.get('description', 'see the schema')})"
    return error.message


def _with_defaults(validator_class):
    """A validator class that fills ``default`` values while validating."""
    validate_props = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for prop, sub in properties.items():
                if "default" in sub and prop not in instance:
                    instance[prop] = copy.deepcopy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


def validate(data: dict, schema_name: str, source: str, locate=None) -> dict:
    """Validate ``data`` against a packaged schema, fill defaults, return the filled copy.

    ``locate(path_parts) -> str`` may name the file that set a failing key (merged configs).
    """
    data = copy.deepcopy(data)
    cls = _with_defaults(jsonschema.Draft202012Validator)
    error = jsonschema.exceptions.best_match(cls(load_schema(schema_name)).iter_errors(data))
    if error is not None:
        parts = list(error.absolute_path)
        if error.validator == "required" and isinstance(error.instance, dict):
            missing = [k for k in error.validator_value if k not in error.instance]
            parts = parts + missing[:1]
        if error.validator == "additionalProperties" and isinstance(error.instance, dict):
            extra = sorted(set(error.instance) - set(error.schema.get("properties", {})))
            parts = parts + extra[:1]
        where = locate(parts) if locate else source
        raise ConfigError(f"{where}: key '{key_path(parts)}': {_describe(error)}")
    return data


def file_setting(parts: list, files: list[str], default: str) -> str:
    """The last of ``files`` whose YAML sets the key path ``parts`` (else ``default``)."""
    for path in reversed(files):
        try:
            node: Any = yaml.load(Path(path).read_text(), Loader=_SAFE_LOADER)
        except (OSError, yaml.YAMLError):
            continue
        for part in parts:
            try:
                node = node[part]
            except (KeyError, IndexError, TypeError):
                break
        else:
            return str(path)
    return default
