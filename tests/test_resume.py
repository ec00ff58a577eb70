"""An interrupted run resumes with the README's own command, and the same config gives the same bytes.

Each test interrupts the README's command (``snakemake --cores 2``, smoke config, ``profiles/default``) on a
fresh copy of the workflow while jobs are running, runs the same command again, and compares every CSV, NPZ
and JSON it built with the session's uninterrupted smoke build, byte for byte (two uninterrupted runs in
fresh folders are compared in test_workflow.py).
"""

import os
import signal
from pathlib import Path

import pytest

from smoke import (content_files, copy_workflow, descendants, interrupted_run, run_readme_command,
                   start_and_wait_for_job)

# a slice of the DAG with tables, NPZ arrays and JSON sidecars: device model, gates, superoperators, a landscape
# and the optimum read from it (a job that can only start after the landscape job: the interrupted run has
# work left that it never starts, however Snakemake treats the job that runs when the signal lands)
TARGETS = ("results/device/bias1.json", "results/superops/bias1.csv", "results/landscape/bias1_tg16_pi.npz",
           "results/landscape/optimum_bias1_tg16_pi.csv")
JOB = "landscape"  # the signal lands while a landscape job runs (seconds long, writes an NPZ)


def same_bytes(work: Path, reference: Path) -> None:
    """Every content file under ``work/results`` equals the reference's; the targets were built."""
    built, ref = content_files(work), content_files(reference)
    assert set(TARGETS) <= set(built)
    differing = sorted(k for k, v in built.items() if ref.get(k) != v)
    assert not differing, f"differ from the uninterrupted build: {differing}"


def resume(work: Path) -> None:
    out = run_readme_command(work, *TARGETS)
    assert out.returncode == 0, out.stdout[-3000:]


@pytest.mark.parametrize("sig, group", [(signal.SIGINT, False), (signal.SIGTERM, False), (signal.SIGKILL, True)],
                         ids=["SIGINT", "SIGTERM", "SIGKILL-all"])
def test_interrupted_run_resumes_to_the_same_bytes(smoke_build, tmp_path, sig, group):
    work = copy_workflow(tmp_path)
    assert interrupted_run(work, *TARGETS, script=JOB, sig=sig, group=group) != 0
    assert not all((work / t).exists() for t in TARGETS), "the run finished before the interrupt"
    resume(work)
    same_bytes(work, smoke_build)


def test_a_killed_job_fails_the_run_and_the_same_command_completes_it(smoke_build, tmp_path):
    """SIGKILL of a running job (say, the out-of-memory killer): the run stops naming it, a rerun completes."""
    import subprocess

    work = copy_workflow(tmp_path)
    proc = start_and_wait_for_job(work, *TARGETS, script=JOB, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True)
    for pid in descendants(proc.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    log, _ = proc.communicate(timeout=600)
    assert proc.returncode != 0 and "Error in rule" in log
    resume(work)
    same_bytes(work, smoke_build)

