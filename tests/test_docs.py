"""The docs site (docs/): the generated configuration reference covers every key, every page is in a toctree,
and the report's links point at pages that exist. No Sphinx needed (CI's docs step builds the site itself)."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS / "_ext"))

import api_pages  # noqa: E402
import schema_reference  # noqa: E402

from wahwah.report.contents import DOCS_FALLBACK, DOCS_PAGES, docs_link, docs_page  # noqa: E402


def key_paths(data, path: str = "") -> list[str]:
    """Dotted paths of every key of a YAML mapping (list items of mappings as ``path[]``)."""
    out = []
    if isinstance(data, dict):
        for k, v in data.items():
            p = f"{path}.{k}" if path else str(k)
            out += [p] + key_paths(v, p)
    elif isinstance(data, list):
        for item in data:
            out += key_paths(item, path + "[]") if isinstance(item, dict) else []
    return out


def matches(path: str, reference: list[str]) -> bool:
    """``path`` is a reference row, where ``<...>`` stands for any one key."""
    return any(re.fullmatch(re.sub(r"<[^>]*>", "[^.]+", re.escape(r).replace(r"\<", "<").replace(r"\>", ">")),
                            path) for r in reference)


def reference_paths(name: str) -> list[str]:
    return [r["path"] for r in schema_reference.keys(schema_reference.load(name))]


def test_reference_lists_every_key_of_the_run_config():
    reference = reference_paths("config")
    page = schema_reference.render("config")
    keys = sorted(set(key_paths(yaml.safe_load((ROOT / "config/config.yaml").read_text()))))
    missing = [k for k in keys if not matches(k, reference)]
    assert not missing, f"config/config.yaml keys missing from the reference: {missing}"
    for k in keys:
        if k in reference:
            assert f"`{k}`" in page, k
    assert len(keys) > 150  # the whole file was walked


def test_reference_lists_every_key_of_every_device_file():
    reference = reference_paths("device")
    for path in sorted((ROOT / "config/devices").glob("*.yaml")):
        keys = set(key_paths(yaml.safe_load(path.read_text())))
        missing = sorted(k for k in keys if not matches(k, reference))
        assert not missing, f"{path.name}: keys missing from the device reference: {missing}"


def test_reference_rows_carry_schema_facts():
    rows = {r["path"]: r for r in schema_reference.keys(schema_reference.load("config"))}
    levels = rows["numerics.levels"]
    assert levels["type"] == "integer" and levels["default"] == "4" and ">= 3" in levels["allowed"]
    assert "<= 8" in levels["allowed"]
    assert rows["stroboscopic.pulse_parameters"]["allowed"] == "`paper`, `calibrated`"
    assert rows["device"]["required"] and rows["device"]["description"]


def test_a_key_without_a_description_says_so(monkeypatch):
    monkeypatch.setattr(schema_reference, "load", lambda name: {"properties": {"t_ns": {"type": "number", "default": 1}}})
    assert "| `t_ns` | number | ns | `1` |  | (no description) |" in schema_reference.render("config")


def toctree_entries(page: Path) -> list[str]:
    """Docnames (relative to docs/, no suffix) listed by the toctrees of ``page``."""
    entries = []
    for block in re.findall(r"```\{toctree\}\n(.*?)```", page.read_text(), flags=re.S):
        for line in block.splitlines():
            line = line.strip()
            if line and not line.startswith(":"):
                line = re.sub(r"^.*<(.+)>$", r"\1", line)  # "Title <page>"
                entries.append((page.parent.relative_to(DOCS) / line).as_posix().removeprefix("./"))
    return entries


def doc_pages() -> set[str]:
    """Every page of the site: the Markdown sources and the pages the extensions generate."""
    pages = {p.relative_to(DOCS).with_suffix("").as_posix() for p in DOCS.rglob("*.md")
             if "_build" not in p.parts and "_ext" not in p.parts}
    pages |= {f"reference/{name}" for name in schema_reference.PAGES}
    pages |= {f"api/{layer}" for layer in api_pages.LAYERS}
    return pages


def test_every_page_is_in_a_toctree_and_every_entry_exists():
    pages = doc_pages()
    listed = [e for p in DOCS.rglob("*.md") if "_build" not in p.parts for e in toctree_entries(p)]
    assert not set(listed) - pages, f"toctree entries without a page: {sorted(set(listed) - pages)}"
    orphans = pages - set(listed) - {"index"}
    assert not orphans, f"pages in no toctree: {sorted(orphans)}"


def test_tutorials_are_executed_notebooks():
    tutorials = sorted((DOCS / "tutorials").glob("*.md"))
    assert len(tutorials) >= 5
    for path in tutorials:
        text = path.read_text()
        assert "file_format: mystnb" in text and "```{code-cell}" in text, path.name


def test_every_module_has_an_api_page():
    listed = {m for names in api_pages.modules().values() for m in names}
    for path in (ROOT / "src/wahwah").rglob("*.py"):
        if path.name == "__main__.py" or "schemas" in path.parts or path.parent.name == "src":
            continue
        parts = path.relative_to(ROOT / "src").with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        if name != "wahwah":
            assert name in listed, name


def test_report_links_point_at_pages_that_exist():
    pages = doc_pages()
    assert DOCS_FALLBACK in pages
    assert not {p for p in DOCS_PAGES.values() if p not in pages}
    captions = yaml.safe_load((ROOT / "workflow/report/captions.yaml").read_text())
    names = ["scorecard", *captions["figures"], *captions["tables"], "figS3_bias1_tg16", "chip_collisions"]
    for name in names:
        assert docs_page(name) in pages, name
        assert docs_link(name, "BASE/") == f"BASE/{docs_page(name)}.html"
    assert docs_page("fig3") == "modelling/rb" and docs_page("rb_eps") == "modelling/rb"
    assert docs_page("figS3_bias2_tg20") == "modelling/landscape" and docs_page("scorecard") == "results"
    assert docs_page("no_such_figure") == DOCS_FALLBACK


@pytest.mark.parametrize("template", ["figure", "table", "scorecard"])
def test_report_captions_carry_the_link(template):
    from docutils.core import publish_parts
    from jinja2 import Environment

    params = type("P", (), {"caption": "A caption.", "data": "", "holds": "what it holds", "ratio_tolerance": 1.5,
                            "zero_tolerance": {"1": 0.01}, "configfiles": ["config/config.yaml"],
                            "docs": docs_link("fig3", "../docs/_build/html/")})
    sm = type("S", (), {"params": params, "wildcards": type("W", (), {"name": "fig3", "table": "rb_eps"})})
    text = Environment(trim_blocks=True, lstrip_blocks=True).from_string(
        (ROOT / f"workflow/report/{template}.rst").read_text()).render(snakemake=sm)
    body = publish_parts(text, writer="html", settings_overrides={"report_level": 2, "halt_level": 2})["html_body"]
    assert 'href="../docs/_build/html/modelling/rb.html"' in body


def test_default_link_is_relative_to_the_report(monkeypatch):
    monkeypatch.delenv("WAHWAH_DOCS_URL", raising=False)
    link = docs_link("fig2")
    assert link == "../docs/_build/html/modelling/device.html"
    # results/report.html + ../docs/_build/html/... is the clone's built docs
    assert (ROOT / "results" / link).resolve() == ROOT / "docs/_build/html/modelling/device.html"
    monkeypatch.setenv("WAHWAH_DOCS_URL", "https://example.org/wahwah/")
    assert docs_link("fig2") == "https://example.org/wahwah/modelling/device.html"


def test_docstrings_render_without_warnings():
    """Every docstring autodoc shows, after the docs' own escaping, parses as reST without a warning
    (CI's docs build turns any into an error); Sphinx's roles stand in as plain literals here."""
    import importlib
    import inspect

    from docutils.core import publish_doctree
    from docutils.parsers.rst import roles
    from docutils.utils import Reporter

    def literal(name, rawtext, text, lineno, inliner, options=None, content=None):
        from docutils import nodes
        return [nodes.literal(rawtext, text)], []

    for role in ("func", "class", "data", "mod", "meth", "attr", "exc", "obj", "const"):
        roles.register_local_role(role, literal)
        roles.register_local_role(f"py:{role}", literal)

    problems = []
    for names in api_pages.modules().values():
        for name in names:
            module = importlib.import_module(name)
            objects = [(name, module)] + [
                (f"{name}.{k}", v) for k, v in vars(module).items()
                if (inspect.isfunction(v) or inspect.isclass(v)) and getattr(v, "__module__", None) == name
                and not k.startswith("_")]  # autodoc's members: public ones
            objects += [(f"{o}.{k}", v) for o, c in objects[1:] if inspect.isclass(c)
                        for k, v in vars(c).items() if inspect.isfunction(v) and not k.startswith("_")]
            for label, obj in objects:
                doc = inspect.getdoc(obj)
                if not doc:
                    continue
                text = "\n".join(api_pages.separate_indented([api_pages.escape_line(x) for x in doc.splitlines()]))
                tree = publish_doctree(text, settings_overrides={"report_level": Reporter.SEVERE_LEVEL + 1,
                                                                 "halt_level": Reporter.SEVERE_LEVEL + 1,
                                                                 "warning_stream": False})
                messages = [m for m in tree.findall(lambda n: n.tagname == "system_message")
                            if int(m["level"]) >= Reporter.WARNING_LEVEL]
                problems += [f"{label}: {m.astext()[:120]}" for m in messages]
    assert not problems, "\n".join(problems[:20])


@pytest.mark.parametrize("name", sorted(schema_reference.PAGES))
def test_every_schema_key_has_a_description(name):
    """The reference is the keys' documentation: a new key comes with its `description:` in the schema."""
    missing = [r["path"] for r in schema_reference.keys(schema_reference.load(name)) if not r["description"]]
    assert not missing, f"src/wahwah/config/schemas/{name}.schema.yaml: keys without a description: {missing}"
