"""Which library files a module depends on: the closure of its ``wahwah`` imports.

Workflow rules list these files as inputs, so that editing a module reruns exactly the
jobs whose code imports it (directly or through other modules).
"""

from __future__ import annotations

import ast
from functools import lru_cache
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent


def module_file(name: str, root: Path = PACKAGE) -> Path | None:
    """File of module ``name`` ('physics/engine' or 'wahwah.physics.engine'), or None if there is none."""
    parts = name.removeprefix("wahwah").strip(".").replace(".", "/").strip("/")
    for path in (root / f"{parts}.py", root / parts / "__init__.py"):
        if parts and path.is_file():
            return path
    return root / "__init__.py" if not parts else None


def imported_modules(path: Path) -> frozenset[str]:
    """Dotted ``wahwah`` modules imported by the file at ``path`` (``from wahwah.x import y``: x and x.y).

    Parsed once per version of the file (the workflow asks for the closures of some sixty rules at parse time)."""
    return _imported_modules(Path(path), Path(path).stat().st_mtime_ns)


@lru_cache(maxsize=None)
def _imported_modules(path: Path, mtime_ns: int) -> frozenset[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "wahwah":
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            names.update(a.name for a in node.names if a.name.split(".")[0] == "wahwah")
    return frozenset(names)


def dependency_files(*names: str, root: Path = PACKAGE) -> list[Path]:
    """The files of ``names`` and of every module they import, transitively, with their packages' ``__init__``.

    Raises FileNotFoundError for a named module that does not exist.
    """
    todo = []
    for name in names:
        path = module_file(name, root)
        if path is None:
            raise FileNotFoundError(f"no module {name!r} under {root}")
        todo.append(path)
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for parent in path.relative_to(root).parents:
            seen.add(root / parent / "__init__.py")
        for mod in imported_modules(path):
            found = module_file(mod, root)
            if found is not None:
                todo.append(found)
    return sorted(seen)
