"""The smoke workflow for the tests: copies of the workflow, the README's command on them, one shared build.

The README's command (``snakemake --cores 2`` with ``--configfile tests/config/smoke.yaml``) runs as a user
runs it: the command-line program in the workflow's folder, so ``profiles/default`` applies. One full build
is shared by every test of a session (``shared_build``): under pytest-xdist the first worker builds it and the
others wait on a file lock. ``WAHWAH_SMOKE_DIR`` names the folder to build it in (CI points it at the clone,
so that its smoke step finds the results the tests built and has nothing left to do).
"""

from __future__ import annotations

import fcntl
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COPY = ["Snakefile", "workflow", "config", "src", "tests/config", "profiles"]
SMOKE = "tests/config/smoke.yaml"
# artifacts whose bytes must be a function of config, code and package versions (benchmarks and logs aside)
CONTENT_SUFFIXES = {".csv", ".npz", ".json"}
DONE = ".smoke-build-complete"


def copy_workflow(dest: Path) -> Path:
    """A copy of the workflow, config and library in ``dest`` (no results)."""
    for item in COPY:
        src, dst = ROOT / item, dest / item
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, dst, symlinks=True, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(src, dst)
    return dest


def readme_command(*targets: str, configfiles=()) -> list[str]:
    """The README's command on the smoke config (with extra config files and targets)."""
    files = [SMOKE, *map(str, configfiles)]
    return [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", *files, "--", *targets]


def run_readme_command(workdir: Path, *targets: str, configfiles=(), timeout=3600) -> subprocess.CompletedProcess:
    """Run the README's command in ``workdir``; its output is kept in ``workdir/snakemake.log``."""
    out = subprocess.run(readme_command(*targets, configfiles=configfiles), cwd=workdir, text=True,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    (workdir / "snakemake.log").write_text(out.stdout)
    return out


def descendants(pid: int) -> list[int]:
    """Every process below ``pid``, started by any of its threads (Linux /proc)."""
    children = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            children += map(int, (task / "children").read_text().split())
        except (FileNotFoundError, ProcessLookupError):
            pass
    return [d for c in children for d in (c, *descendants(c))]


def running_job(pid: int, script: str) -> bool:
    """Whether a job running the workflow script ``script`` (e.g. 'landscape') is among ``pid``'s processes."""
    for d in descendants(pid):
        try:
            if f".{script}.py" in Path(f"/proc/{d}/cmdline").read_text():
                return True
        except (FileNotFoundError, ProcessLookupError):
            pass
    return False


def start_and_wait_for_job(workdir: Path, *targets: str, script: str, **popen) -> subprocess.Popen:
    """Start the README's command; return once a job of ``script`` is running (so a signal lands mid-job)."""
    # SIGINT as a terminal delivers it: a shell starts background jobs with SIGINT ignored, and an ignored
    # signal stays ignored in every child (Python then installs no KeyboardInterrupt handler)
    proc = subprocess.Popen(readme_command(*targets), cwd=workdir, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **popen)
    deadline = time.monotonic() + 900
    while not running_job(proc.pid, script):
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            raise RuntimeError(f"the run ended (code {proc.returncode}) before a {script} job ran")
        time.sleep(0.05)
    return proc


def interrupted_run(workdir: Path, *targets: str, script: str, sig: int, group: bool = False) -> int:
    """The README's command, sent ``sig`` while a job of ``script`` runs; its exit code.

    ``group`` sends the signal to the whole process group (Snakemake and its running jobs), as a killed
    terminal or a job scheduler does; otherwise only Snakemake's own process gets it.
    """
    proc = start_and_wait_for_job(workdir, *targets, script=script, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
    os.killpg(proc.pid, sig) if group else proc.send_signal(sig)
    return proc.wait(timeout=300)


def content_files(workdir: Path) -> dict[str, bytes]:
    """Every CSV, NPZ and JSON under ``results/`` but benchmarks and logs: relative path -> bytes."""
    results = workdir / "results"
    return {str(p.relative_to(workdir)): p.read_bytes() for p in sorted(results.rglob("*"))
            if p.suffix in CONTENT_SUFFIXES and p.is_file() and not p.name.startswith(".")
            and not {"benchmarks", "logs"} & set(p.relative_to(results).parts)}


def shared_build(base: Path) -> Path:
    """The smoke workflow built once (across pytest-xdist workers) by the README's command; its folder.

    A failed build fails every test that needs it with the same message (no worker builds it again).
    """
    workdir = Path(os.environ.get("WAHWAH_SMOKE_DIR", base / "smoke-build")).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    failed = base / "smoke-build-failed.log"
    with open(base / "smoke-build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (workdir / DONE).exists() and not failed.exists():
            if not (workdir / "Snakefile").exists():
                copy_workflow(workdir)
            out = run_readme_command(workdir)
            if out.returncode == 0:
                (workdir / DONE).write_text("")
            else:
                failed.write_text(out.stdout[-4000:])
    if failed.exists():
        raise RuntimeError(f"the smoke build failed in {workdir}:\n{failed.read_text()}")
    return workdir


def copy_build(build: Path, dest: Path) -> Path:
    """A copy of a built workflow folder, results and Snakemake's records included (mtimes kept)."""
    copy_workflow(dest)
    for item in ("results", ".snakemake/metadata"):
        if (build / item).exists():
            shutil.copytree(build / item, dest / item, symlinks=True, dirs_exist_ok=True)
    return dest
