"""The README's two commands timed side by side for two commits: fresh clones, same machine, same hour.

    python benchmarks/workflow_speed.py OLD [NEW] [--what workflow tests dry-run] [--repeats N] [--configfile F]

Each commit is cloned (``git clone --local``) into a scratch folder and run there with this interpreter and
``PYTHONPATH=<clone>/src``, so that each clone's library is the one imported (the workflow's scripts put their
own checkout's ``src`` first anyway). The runs of the two commits alternate (old, new, old, new, ...), so that a
machine whose speed drifts is sampled evenly; the table gives the median wall time of each command per commit
and the ratio old/new. ``NEW`` defaults to ``HEAD``; ``--configfile`` runs the workflow on another config (the
smoke config for a quick look). The interpreter needs every dependency of both commits (``.[test]``).
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "--cores", "2"]
COMMANDS = {
    "workflow": lambda cfg: [*SNAKEMAKE, *(["--configfile", cfg] if cfg else [])],
    "dry-run": lambda cfg: [*SNAKEMAKE, "-n", *(["--configfile", cfg] if cfg else [])],
    "tests": lambda cfg: [sys.executable, "-m", "pytest", "-q"],
}


def clone(commit: str, dest: Path) -> Path:
    subprocess.run(["git", "clone", "--quiet", "--local", "--no-checkout", str(ROOT), str(dest)], check=True)
    subprocess.run(["git", "checkout", "--quiet", commit], cwd=dest, check=True)
    return dest


def timed(command: list[str], cwd: Path) -> float:
    """Wall time (s) of ``command`` in ``cwd`` with that checkout's library; raises on failure."""
    env = {**os.environ, "PYTHONPATH": str(cwd / "src")}
    env.pop("WAHWAH_SMOKE_DIR", None)
    start = time.perf_counter()
    out = subprocess.run(command, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seconds = time.perf_counter() - start
    if out.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed in {cwd}:\n{out.stdout[-3000:]}")
    return seconds


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new", nargs="?", default="HEAD")
    ap.add_argument("--what", nargs="+", choices=list(COMMANDS), default=["workflow", "tests"])
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--configfile", help="a run config for the workflow (default: config/config.yaml)")
    args = ap.parse_args(argv)
    scratch = Path(tempfile.mkdtemp(prefix="wahwah-speed-"))
    times: dict[tuple[str, str], list[float]] = {}
    try:
        for what in args.what:
            for repeat in range(args.repeats):
                for commit in (args.old, args.new):
                    work = clone(commit, scratch / f"{what}-{commit}-{repeat}")
                    seconds = timed(COMMANDS[what](args.configfile), work)
                    times.setdefault((what, commit), []).append(seconds)
                    print(f"{what} at {commit} (run {repeat + 1}): {seconds:.1f} s", flush=True)
                    shutil.rmtree(work, ignore_errors=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"\n| command | {args.old} (s) | {args.new} (s) | ratio |\n|---|---|---|---|")
    for what in args.what:
        old, new = (statistics.median(times[(what, c)]) for c in (args.old, args.new))
        print(f"| {what} | {old:.1f} | {new:.1f} | {old / new:.2f} |")
    print(f"\nmedians of {args.repeats} run(s) each, alternating commits; {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
