"""The API pages, one per layer of ``src/wahwah`` (src/wahwah/README.md), every module listed: written at build start.

``modules()`` works without Sphinx (``tests/test_docs.py`` checks that every module has a page).
"""

from __future__ import annotations

import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "src" / "wahwah"
OUT = ROOT / "docs" / "api"
LAYERS = {  # page -> (title, what it holds); the order of the layers
    "config": "run config and device files: load, merge, validate",
    "physics": "device model, Hamiltonian, pulses, AWG playback, propagators, superoperators, noise, open-system engine",
    "control": "gate calibration, gate set, landscapes, Wah-Wah optimiser, optimal pulses, design, speed limits",
    "experiments": "what runs on the simulated device (strobe, coherence, virtual Z, RB, QPT, robustness, chip, ...)",
    "analysis": "fits and inversions of experiment data (coherence, RB models, QPT, inference, predictions)",
    "report": "scorecard rows, device summaries, the judged scorecard page, what the HTML report holds",
    "figures": "one module per figure and a shared style; never simulates",
    "cli": "the `wahwah` console command, one module per command",
    "support": "`io`, `cache`, `sources`: artifacts with metadata, hash-keyed cache, module dependency closure",
}


def modules() -> dict[str, list[str]]:
    """Layer page -> dotted names of its modules (packages' ``__init__`` as the package itself)."""
    pages = {name: [] for name in LAYERS}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in ("__init__", "__main__"):
            parts = parts[:-1]
            if path.name == "__main__.py":
                continue
        if len(parts) == 1:  # wahwah itself
            continue
        if "schemas" in parts:
            continue
        layer = parts[1] if parts[1] in LAYERS and (len(parts) > 2 or path.name == "__init__.py") else "support"
        pages[layer].append(".".join(parts))
    return pages


def render(layer: str, names: list[str]) -> str:
    out = [f"# `{layer}`" if layer != "support" else "# Support modules", "", LAYERS[layer][0].upper() + LAYERS[layer][1:] + ".",
           ""]
    for name in names:
        out += [f"## `{name}`", "", "```{eval-rst}", f".. automodule:: {name}", "```", ""]
    return "\n".join(out)


def write_all(out: pathlib.Path = OUT) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for layer, names in modules().items():
        path = out / f"{layer}.md"
        text = render(layer, names)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)


# The docstrings are plain text with code in ``double backquotes``, roles (:func:`...`), *emphasis* and
# "* " bullets: a |x| or a*b elsewhere is maths, not a reST substitution or emphasis, so it is escaped.
_KEEP = re.compile(r"(``.+?``|:[a-z:]+:`[^`]+`|^\s*[*-] |(?<![\w*\\])\*\*?[^\s*][^*]*?(?<![\s\\])\*\*?(?![\w*]))")


def escape_line(line: str) -> str:
    """``line`` with | and * escaped outside literals, roles, emphasis and a leading bullet."""
    parts = _KEEP.split(line)
    for i in range(0, len(parts), 2):
        parts[i] = re.sub(r"(?<=\w)_(?!\w)", r"\\_", parts[i].replace("|", "\\|").replace("*", "\\*"))
    return "".join(parts)


_BULLET = re.compile(r"^\s*([*-]|\d+\.) ")


def separate_indented(lines: list[str]) -> list[str]:
    """A blank line around a plain-text indented block (a formula under its sentence), not inside a list."""
    out, prev_indent, list_indent, in_block = [], None, None, False
    for line in lines:
        if not line.strip():
            out.append(line)
            prev_indent, in_block = None, False
            continue
        indent = len(line) - len(line.lstrip())
        if _BULLET.match(line):
            list_indent = indent
        elif list_indent is not None and indent <= list_indent:  # a paragraph right after a list
            list_indent = None
            if out and out[-1].strip():
                out.append("")
                prev_indent, in_block = None, False
        if prev_indent is not None and list_indent is None and not out[-1].rstrip().endswith("::"):
            if indent > prev_indent and not in_block:
                out.append("")
                in_block = True
            elif indent < prev_indent and in_block:
                out.append("")
                in_block = False
        out.append(line)
        prev_indent = indent
    return out


def _escape_docstring(app, what, name, obj, options, lines):
    lines[:] = separate_indented([escape_line(line) for line in lines])


def setup(app):
    app.connect("builder-inited", lambda app: write_all())
    app.connect("autodoc-process-docstring", _escape_docstring, priority=400)  # before napoleon
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
