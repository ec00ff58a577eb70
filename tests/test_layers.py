"""The package's layers: each subpackage imports only from the ones before it."""

import ast
import re
from pathlib import Path

import pytest

from wahwah.sources import PACKAGE, dependency_files, imported_modules

# Layer order; io, cache and sources sit at the top and import nothing of these.
LAYERS = ["config", "physics", "control", "experiments", "analysis", "report", "figures", "cli"]
BASE = {"__init__", "io", "cache", "sources", "scheduling"}


def layer_of(module: str) -> int:
    """Rank of a dotted wahwah module or name; -1 for the base modules (and names like __version__)."""
    first = module.removeprefix("wahwah").strip(".").split(".")[0]
    return LAYERS.index(first) if first in LAYERS else -1


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).with_suffix("")
        yield ".".join(rel.parts), path


def test_every_module_belongs_to_a_layer():
    for name, _ in modules():
        assert name.split(".")[0] in BASE | set(LAYERS), name


@pytest.mark.parametrize("name,path", list(modules()), ids=lambda x: str(x))
def test_no_module_imports_a_later_layer(name, path):
    rank = layer_of(name)
    if name.split(".")[0] == "cli":  # the console command (a package) uses every layer but the figures
        assert not any(m.startswith("wahwah.figures") for m in imported_modules(path))
        return
    for imported in imported_modules(path):
        assert layer_of(imported) <= rank, f"{name} (layer {LAYERS[rank] if rank >= 0 else 'base'}) imports {imported}"


def test_no_relative_imports_hide_from_the_check():
    for name, path in modules():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                assert node.level == 0, f"{name}: relative import of {node.module}"


def test_dependency_closure_follows_imports_and_rejects_unknown_modules():
    files = {str(p.relative_to(PACKAGE)) for p in dependency_files("physics/engine")}
    assert {"physics/engine.py", "physics/superop.py", "physics/decoherence.py", "cache.py",
            "physics/__init__.py", "__init__.py"} <= files
    assert not any(f.startswith(("control/", "experiments/")) for f in files)
    with pytest.raises(FileNotFoundError):
        dependency_files("physics/no_such_module")


def test_every_rule_names_existing_modules():
    """Each src(...) name in the rule files resolves to a module (the workflow also refuses to load)."""
    root = Path(__file__).resolve().parents[1] / "workflow" / "rules"
    names = set()
    for smk in root.glob("*.smk"):
        for call in re.findall(r"src\(([^)]*)\)", smk.read_text()):
            names.update(re.findall(r'"([\w/]+)"', call))
    names.update(re.findall(r'"(figures/\w+)"', (root / "decoherence.smk").read_text()))
    assert names
    for n in names:
        dependency_files(n)
