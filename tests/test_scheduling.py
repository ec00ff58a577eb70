"""Snakemake's scheduler with the workflow's timer work-around (wahwah/scheduling.py): bounded threads, every job run."""

import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
JOBS = 40

SNAKEFILE = f"""
import sys
sys.path.insert(0, {str(SRC)!r})
if config.get("patched"):
    from wahwah.scheduling import one_reevaluation_timer
    assert one_reevaluation_timer()

rule all:
    input: "threads.txt"

rule one:
    output: "out/{{i}}.txt"
    shell: "echo {{wildcards.i}} > {{output}}"

rule count:  # after every other job: the threads of Snakemake's process (the shell's parent)
    input: expand("out/{{i}}.txt", i=range({JOBS}))
    output: "threads.txt"
    shell: "awk '/^Threads:/ {{{{print $2}}}}' /proc/$PPID/status > {{output}}"
"""


def _threads_at_the_end(tmp_path: Path, patched: bool) -> int:
    work = tmp_path / ("patched" if patched else "plain")
    work.mkdir()
    (work / "Snakefile").write_text(SNAKEFILE)
    out = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "--scheduler", "greedy", "-q",
                          "--config", f"patched={int(patched)}"], cwd=work, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert len(list((work / "out").iterdir())) == JOBS
    return int((work / "threads.txt").read_text())


@pytest.mark.skipif(not Path("/proc/self/status").is_file(), reason="reads /proc (Linux)")
@pytest.mark.parametrize("patched", [False, True], ids=["snakemake", "one_timer"])
def test_scheduler_threads_stay_bounded_with_one_timer_and_every_job_runs(tmp_path, patched):
    """Without the work-around each finished job leaves a timer chain behind (threads grow with the jobs run);
    with it the scheduler holds one, and the run still completes every job."""
    threads = _threads_at_the_end(tmp_path, patched)
    if patched:
        assert threads <= 8
    else:  # documents the upstream behaviour the work-around exists for (fails once Snakemake fixes it)
        assert threads > JOBS // 4
