"""The checks of a SLURM run (tests/cluster/check_slurm_run.py) on a synthetic log: they pass a run
whose every cluster job went through sbatch and completed, and catch each way one can fail."""

import sys

import numpy as np
import pytest
from matplotlib import pyplot as plt

from conftest import ROOT

sys.path.insert(0, str(ROOT / "tests" / "cluster"))
from check_slurm_run import check_accounting, compare_trees  # noqa: E402

HEADER = ("[Fri Dec 18 07:36:55 2026]\n{local}rule {rule}:\n"
          "    input: a\n    output: b\n    jobid: {jobid}\n    reason: x\n")
LOG = (HEADER.format(local="", rule="landscape", jobid=18)
       + "Job 18 has been submitted with SLURM jobid 7 (log: /x/7.log).\n"
       + HEADER.format(local="local", rule="fig1", jobid=4)
       + "2 of 2 steps (100%) done\n")
JOBCOMP = "JobId=7 UserId=root(0) Name=uuid JobState=COMPLETED Partition=standard ExitCode=0:0\n"
SQUEUE = "7|rule_landscape_wildcards_1_16_pi\n"


def test_a_clean_run_passes():
    assert check_accounting(LOG, JOBCOMP, SQUEUE, {"fig1"}) == []


@pytest.mark.parametrize("log, jobcomp, squeue, localrules, expected", [
    (LOG.replace("Job 18 has been submitted", "Job 18 was not submitted"), JOBCOMP, SQUEUE, {"fig1"}, "no sbatch"),
    (LOG, JOBCOMP.replace("COMPLETED", "OUT_OF_MEMORY"), SQUEUE, {"fig1"}, "state OUT_OF_MEMORY"),
    (LOG, JOBCOMP.replace("ExitCode=0:0", "ExitCode=1:0"), SQUEUE, {"fig1"}, "exit 1:0"),
    (LOG, "", SQUEUE, {"fig1"}, "state none"),
    (LOG, JOBCOMP, "7|rule_landscape_optimum_wildcards_1\n", {"fig1"}, "has comment"),
    (LOG, JOBCOMP, SQUEUE, set(), "not a declared local rule"),
    (LOG.replace("(100%)", "(50%)"), JOBCOMP, SQUEUE, {"fig1"}, "did not finish"),
    (LOG + "Job 99 has been submitted with SLURM jobid 8\n", JOBCOMP, SQUEUE, {"fig1"}, "belong to no job"),
])
def test_each_failure_is_named(log, jobcomp, squeue, localrules, expected):
    problems = check_accounting(log, jobcomp, squeue, localrules)
    assert any(expected in p for p in problems), problems


def _figure(path, metadata):
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    fig.savefig(path, metadata=metadata)
    plt.close(fig)


def test_trees_compare_bytes_and_figures_up_to_metadata(tmp_path):
    ref, run = tmp_path / "ref", tmp_path / "run"
    for root in (ref, run):
        (root / "tables").mkdir(parents=True)
        (root / "benchmarks").mkdir()
        (root / "tables" / "a.csv").write_text("x,y\n1,2\n")
        np.save(root / "tables" / "b.npy", np.arange(3.0))
    (run / "benchmarks" / "t.tsv").write_text("s\n1.0\n")  # timings are not compared
    _figure(ref / "f.png", {"Software": "one"})
    _figure(run / "f.png", {"Software": "two"})
    _figure(ref / "g.pdf", {"CreationDate": None})
    _figure(run / "g.pdf", {"CreationDate": None})
    problems, counts = compare_trees(run, ref)
    assert problems == [] and counts["metadata only"] == 1 and counts["identical"] == 3

    (run / "tables" / "a.csv").write_text("x,y\n1,3\n")
    (run / "tables" / ".a.csv.tmp1.csv").write_text("partial")  # an atomic write's leftover
    problems, _ = compare_trees(run, ref)
    assert problems == ["not in the reference: tables/.a.csv.tmp1.csv", "differs: tables/a.csv"]
