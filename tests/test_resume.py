"""An interrupted run resumes with the README's own command, and the same config gives the same bytes.

Each test interrupts the README's command (``snakemake --cores 2``, smoke config, ``profiles/default``) on a
fresh copy of the workflow while jobs are running, runs the same command again, and compares every CSV, NPZ
and JSON it built with the session's uninterrupted smoke build, byte for byte (two uninterrupted runs in
fresh folders are compared in test_workflow.py).
"""

import os
import signal
import time
from pathlib import Path

import pytest

from smoke import content_files, copy_workflow, interrupted_run, run_readme_command

# a slice of the DAG with tables, NPZ arrays and JSON sidecars: device model, gates, superoperators, a landscape
TARGETS = ("results/device/bias1.json", "results/superops/bias1.csv", "results/landscape/bias1_tg16_pi.npz")
MID_RUN = "results/gates/bias1.csv"  # exists once the superoperator and landscape jobs can start


def same_bytes(work: Path, reference: Path) -> None:
    """Every content file under ``work/results`` equals the reference's; the targets were built."""
    built, ref = content_files(work), content_files(reference)
    assert set(TARGETS) <= set(built)
    differing = sorted(k for k, v in built.items() if ref.get(k) != v)
    assert not differing, f"differ from the uninterrupted build: {differing}"


def resume(work: Path) -> None:
    out = run_readme_command(work, *TARGETS)
    assert out.returncode == 0, out.stdout[-3000:]


def descendants(pid: int) -> list[int]:
    """Every process below ``pid``, started by any of its threads (Linux /proc)."""
    children = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            children += map(int, (task / "children").read_text().split())
        except (FileNotFoundError, ProcessLookupError):
            pass
    return [d for c in children for d in (c, *descendants(c))]


@pytest.mark.parametrize("sig, group", [(signal.SIGINT, False), (signal.SIGTERM, False), (signal.SIGKILL, True)],
                         ids=["SIGINT", "SIGTERM", "SIGKILL-all"])
def test_interrupted_run_resumes_to_the_same_bytes(smoke_build, tmp_path, sig, group):
    work = copy_workflow(tmp_path)
    assert interrupted_run(work, *TARGETS, when=MID_RUN, sig=sig, group=group) != 0
    assert not all((work / t).exists() for t in TARGETS), "the run finished before the interrupt"
    resume(work)
    same_bytes(work, smoke_build)


def test_a_killed_job_fails_the_run_and_the_same_command_completes_it(smoke_build, tmp_path):
    """SIGKILL of a running job (say, the out-of-memory killer): the run stops naming it, a rerun completes."""
    import subprocess

    from smoke import readme_command

    work = copy_workflow(tmp_path)
    proc = subprocess.Popen(readme_command(*TARGETS), cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    deadline = time.monotonic() + 900
    while not (work / MID_RUN).exists() or not descendants(proc.pid):
        assert proc.poll() is None and time.monotonic() < deadline, "the run ended before a job could be killed"
        time.sleep(0.05)
    for pid in descendants(proc.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    log, _ = proc.communicate(timeout=600)
    assert proc.returncode != 0 and "Error in rule" in log
    resume(work)
    same_bytes(work, smoke_build)

