"""The workflow's rules as written in its files (Snakefile, workflow/rules/*.smk), without running
Snakemake: every rule, whether it is a declared local rule, its `threads:` and `resources:`."""

import re
from dataclasses import dataclass, field
from pathlib import Path

RULE = re.compile(r"^(\s*)rule (\w+):\s*$")
LOCALRULES = re.compile(r"^(\s*)localrules:\s*(.*)$")
DIRECTIVE = re.compile(r"^(\s+)(\w+):\s*(.*)$")
RESOURCE = re.compile(r"^\s*(\w+)\s*=\s*(.+?),?\s*$")


@dataclass
class Rule:
    name: str
    file: str
    threads: str | None = None
    resources: dict[str, str] = field(default_factory=dict)
    local: bool = False


def _blocks(lines: list[str], start: int, indent: int):
    """Lines after ``start`` indented deeper than ``indent`` (blank lines included)."""
    end = start + 1
    while end < len(lines) and (not lines[end].strip() or len(lines[end]) - len(lines[end].lstrip()) > indent):
        end += 1
    return lines[start + 1:end]


def workflow_rules(root: str | Path) -> dict[str, Rule]:
    """Rules by name, from ``root``/Snakefile and ``root``/workflow/rules/*.smk."""
    root, rules, local = Path(root), {}, set()
    for path in [root / "Snakefile", *sorted((root / "workflow" / "rules").glob("*.smk"))]:
        lines = path.read_text().splitlines()
        for i, line in enumerate(lines):
            if m := LOCALRULES.match(line):
                body = [m[2], *_blocks(lines, i, len(m[1]))]
                local |= {name for part in body for name in re.split(r"[\s,]+", part.split("#")[0]) if name}
            elif m := RULE.match(line):
                rule = rules[m[2]] = Rule(m[2], path.relative_to(root).as_posix())
                body = _blocks(lines, i, len(m[1]))
                depth = min((len(b) - len(b.lstrip()) for b in body if b.strip()), default=0)
                for j, sub in enumerate(body):
                    d = DIRECTIVE.match(sub)
                    if not d or len(d[1]) != depth:
                        continue
                    if d[2] == "threads":
                        rule.threads = d[3].split("#")[0].strip()
                    elif d[2] == "resources":
                        for res in _blocks(body, j, len(d[1])):
                            if r := RESOURCE.match(res.split("#")[0]):
                                rule.resources[r[1]] = r[2]
    for name in local & rules.keys():
        rules[name].local = True
    return rules


def localrules(root: str | Path) -> set[str]:
    """Names of the declared local rules."""
    return {name for name, rule in workflow_rules(Path(root)).items() if rule.local}


if __name__ == "__main__":
    import sys

    for r in sorted(workflow_rules(Path(sys.argv[1] if len(sys.argv) > 1 else ".")).values(), key=lambda r: r.file):
        print(f"{r.file:34s} {r.name:28s} {'local' if r.local else '':5s} threads={r.threads} {r.resources}")
