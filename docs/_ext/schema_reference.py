"""The configuration reference, generated from the JSON schemas (one page per schema), so it cannot drift.

The source is ``src/wahwah/config/schemas/*.schema.yaml`` (``workflow/schemas/`` links to it). As a
Sphinx extension it writes ``docs/reference/<name>.md`` when the build starts; ``keys(schema)`` and
``render(name)`` work without Sphinx (``tests/test_docs.py`` uses them).
"""

from __future__ import annotations

import json
import pathlib

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "src" / "wahwah" / "config" / "schemas"
OUT = ROOT / "docs" / "reference"
PAGES = {
    "config": ("Run configuration keys", "`config/config.yaml` and every `--configfile` merged onto it"),
    "device": ("Device file keys", "`config/devices/*.yaml`, the file a run config's `device` names"),
}
NO_DESCRIPTION = "(no description)"
UNITS = {"_ns": "ns", "_us": "µs", "_MHz": "MHz", "_GHz": "GHz", "_deg": "deg", "_GSps": "GS/s", "_rad": "rad"}


def unit(path: str) -> str:
    """The unit a key's name carries (config/README.md: units are in the key names), else ""."""
    last = path.rsplit(".", 1)[-1].removesuffix("[]")
    return next((u for suffix, u in UNITS.items() if last.endswith(suffix)), "")


def load(name: str) -> dict:
    """The schema ``<name>.schema.yaml`` as a mapping."""
    return yaml.safe_load((SCHEMAS / f"{name}.schema.yaml").read_text())


def _resolve(node: dict, root: dict) -> dict:
    """``node`` with a local ``$ref`` merged in (the node's own entries win)."""
    ref = node.get("$ref")
    if not ref:
        return node
    target = root
    for part in ref.removeprefix("#/").split("/"):
        target = target[part]
    merged = dict(_resolve(target, root))
    merged.update({k: v for k, v in node.items() if k != "$ref"})
    return merged


def _type(node: dict, root: dict) -> str:
    node = _resolve(node, root)
    if "oneOf" in node or "anyOf" in node:
        return " or ".join(_type(n, root) for n in node.get("oneOf", node.get("anyOf")))
    t = node.get("type", "any")
    if isinstance(t, list):
        return " or ".join(t)
    if t == "array" and "items" in node:
        return f"list of {_type(node['items'], root)}"
    if "enum" in node and t == "any":
        return "one of the allowed values"
    return t


def _allowed(node: dict, root: dict) -> str:
    node = _resolve(node, root)
    parts = []
    for alt in node.get("oneOf", node.get("anyOf", [])):
        a = _allowed(alt, root)
        if a:
            parts.append(a)
    if "enum" in node:
        parts.append(", ".join(f"`{v}`" for v in node["enum"]))
    bounds = [("minimum", ">= {}"), ("exclusiveMinimum", "> {}"), ("maximum", "<= {}"), ("exclusiveMaximum", "< {}"),
              ("minItems", "at least {} items"), ("maxItems", "at most {} items"),
              ("minProperties", "at least {} entries"), ("pattern", "matches `{}`")]
    parts += [form.format(node[k]) for k, form in bounds if k in node]
    if node.get("uniqueItems"):
        parts.append("unique items")
    if node.get("type") == "array" and "items" in node:
        a = _allowed(node["items"], root)
        if a:
            parts.append(f"each: {a}")
    return "; ".join(parts)


def keys(schema: dict, node: dict | None = None, path: str = "") -> list[dict]:
    """Every key of ``schema`` in document order: path, type, default, allowed, description, required.

    Nested mappings give dotted paths; list items ``path[]``; named entries ``path.<name>``.
    """
    node = _resolve(schema if node is None else node, schema)
    rows = []
    required = set(node.get("required", []))
    children = [(k, v, k in required) for k, v in node.get("properties", {}).items()]
    if isinstance(node.get("additionalProperties"), dict):
        children.append(("<name>", node["additionalProperties"], False))
    for pattern, sub in node.get("patternProperties", {}).items():
        children.append(("<n>" if pattern == "^[0-9]+$" else f"<{pattern}>", sub, False))
    for key, sub, req in children:
        sub_path = f"{path}.{key}" if path else key
        rsub = _resolve(sub, schema)
        rows.append({
            "path": sub_path,
            "type": _type(sub, schema),
            "default": json.dumps(rsub["default"]) if "default" in rsub else "",
            "allowed": _allowed(sub, schema),
            "description": " ".join(str(rsub.get("description", "")).split()),
            "required": req,
        })
        rows += keys(schema, rsub, sub_path)
        if rsub.get("type") == "array" and isinstance(rsub.get("items"), dict):
            rows += keys(schema, rsub["items"], sub_path + "[]")
    return rows


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def render(name: str) -> str:
    """The Markdown page of schema ``name``."""
    schema = load(name)
    title, what = PAGES[name]
    rows = keys(schema)
    missing = sum(not r["description"] for r in rows)
    out = [
        f"# {title}",
        "",
        f"Generated from `src/wahwah/config/schemas/{name}.schema.yaml` when the docs are built "
        f"(`docs/_ext/schema_reference.py`): {what}. {len(rows)} keys, {missing} without a description "
        "in the schema. A key's description, default and allowed values live in the schema only; "
        "edit them there. Paths are dotted; `[]` is an item of a list, `<name>` a key you choose; the unit is "
        "the one the key's name ends in (`_ns`, `_MHz`, ...).",
        "",
        "| key | type | unit | default | allowed | description |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        key = f"`{r['path']}`" + (" (required)" if r["required"] else "")
        default = f"`{_cell(r['default'])}`" if r["default"] else ""
        out.append(f"| {_cell(key)} | {_cell(r['type'])} | {unit(r['path'])} | {default} | {_cell(r['allowed'])} | "
                   f"{_cell(r['description']) or NO_DESCRIPTION} |")
    return "\n".join(out) + "\n"


def write_all(out: pathlib.Path = OUT) -> list[pathlib.Path]:
    """Write one page per schema into ``out`` (only where the text changed, so Sphinx rebuilds less)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name in PAGES:
        path = out / f"{name}.md"
        text = render(name)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
        paths.append(path)
    return paths


def setup(app):
    app.connect("builder-inited", lambda app: write_all())
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
