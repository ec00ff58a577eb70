"""Check a workflow run through SLURM against SLURM's own records and against a local run.

    python tests/cluster/check_slurm_run.py --log SNAKEMAKE.log --jobcomp JOBCOMP.txt \
        --squeue SQUEUE.txt --localrules NAME,NAME... RESULTS REFERENCE

1. Every job of the run that is not a declared local rule was submitted with sbatch (the
   executor's "submitted with SLURM jobid" line), SLURM knows it under the rule's name (squeue's
   comment `rule_<name>...`) and its job-completion record (jobcomp/filetxt) says COMPLETED with
   exit code 0; no SLURM job of the run is unaccounted for; the run finished (100% done).
2. Every file under RESULTS (benchmarks/ and logs/ left out) exists under REFERENCE (a local run's
   results/) with the same bytes; figures (PNG, PDF) whose bytes differ count as equal when only
   metadata differ (same decoded pixels; same PDF without its dates, producer and ID). Files only
   in REFERENCE (its report, outputs of other targets) are counted, not compared: check 1 already
   requires the run to have built its whole DAG.
Prints one line per check and exits 1 if any fails.
"""

import argparse
import re
import sys
from pathlib import Path

SKIP = ("benchmarks", "logs")
PDF_METADATA = re.compile(rb"/(CreationDate|ModDate|Producer|Creator) \([^)]*\)"
                          rb"|/ID \[<[0-9a-fA-F]*> ?<[0-9a-fA-F]*>\]")


def parse_log(text: str) -> tuple[dict[int, tuple[str, bool]], dict[int, int], bool]:
    """Jobs of a Snakemake log: jobid -> (rule, local), jobid -> SLURM job id, whether all were done."""
    jobs = {int(m[3]): (m[2], bool(m[1]))
            for m in re.finditer(r"^(local)?rule (\w+):\n(?:    .*\n)*?    jobid: (\d+)$", text, re.M)}
    submitted = {int(m[1]): int(m[2])
                 for m in re.finditer(r"Job (\d+) has been submitted with SLURM jobid (\d+)", text)}
    done = re.search(r"^(\d+) of \1 steps \(100%\) done$", text, re.M) is not None
    return jobs, submitted, done


def parse_jobcomp(text: str) -> dict[int, dict[str, str]]:
    """jobcomp/filetxt records (one `Key=Value ...` line per finished job) by SLURM job id."""
    records = {}
    for line in text.splitlines():
        fields = dict(item.split("=", 1) for item in line.split() if "=" in item)
        if "JobId" in fields:
            records[int(fields["JobId"])] = fields
    return records


def parse_squeue(text: str) -> dict[int, str]:
    """`squeue --states=all --noheader -o '%i|%k[|...]'` lines: SLURM job id -> comment."""
    rows = (line.split("|") for line in text.splitlines() if "|" in line)
    return {int(row[0]): row[1].strip() for row in rows if row[0].strip().isdigit()}


def check_accounting(log: str, jobcomp: str, squeue: str, localrules: set[str]) -> list[str]:
    """Problems with the run's SLURM accounting (empty when every job went through sbatch)."""
    jobs, submitted, done = parse_log(log)
    records, comments = parse_jobcomp(jobcomp), parse_squeue(squeue)
    problems = [] if done else ["the run did not finish (no '100% done')"]
    if not jobs:
        problems.append("no jobs in the log")
    for jobid, (rule, local) in sorted(jobs.items()):
        if local:
            if rule not in localrules:
                problems.append(f"job {jobid} (rule {rule}) ran locally but {rule} is not a declared local rule")
            continue
        slurm_id = submitted.get(jobid)
        if slurm_id is None:
            problems.append(f"job {jobid} (rule {rule}) has no sbatch submission")
            continue
        record = records.get(slurm_id, {})
        if record.get("JobState") != "COMPLETED" or record.get("ExitCode") != "0:0":
            problems.append(f"job {jobid} (rule {rule}): SLURM job {slurm_id} has state "
                            f"{record.get('JobState', 'none')} exit {record.get('ExitCode', '-')} in jobcomp")
        comment = comments.get(slurm_id, "")
        if comment != f"rule_{rule}" and not comment.startswith(f"rule_{rule}_wildcards_"):
            problems.append(f"job {jobid} (rule {rule}): SLURM job {slurm_id} has comment '{comment}'")
    stray = set(submitted.values()) - {submitted[j] for j in jobs if j in submitted}
    if stray:
        problems.append(f"SLURM jobs {sorted(stray)} belong to no job of the log")
    return problems


def accounting_summary(log: str) -> str:
    jobs, submitted, _ = parse_log(log)
    local = sorted({rule for rule, is_local in jobs.values() if is_local})
    return (f"{len(jobs)} jobs: {len(submitted)} through sbatch, {len(jobs) - len(submitted)} local "
            f"({', '.join(local) or 'none'})")


def figures_equal(a: Path, b: Path) -> bool:
    """Whether two figure files differ at most in metadata."""
    if a.suffix == ".png":
        from matplotlib.image import imread
        import numpy as np
        pa, pb = imread(a), imread(b)
        return pa.shape == pb.shape and np.array_equal(pa, pb)
    if a.suffix == ".pdf":
        return PDF_METADATA.sub(b"", a.read_bytes()) == PDF_METADATA.sub(b"", b.read_bytes())
    return False


def compare_trees(results: Path, reference: Path) -> tuple[list[str], dict[str, int]]:
    """Differences between two results folders (benchmarks/ and logs/ left out), and counts."""
    def files(root):
        return {p.relative_to(root).as_posix() for p in root.rglob("*")
                if p.is_file() and p.relative_to(root).parts[0] not in SKIP}

    mine, theirs = files(results), files(reference)
    problems = [f"not in the reference: {f}" for f in sorted(mine - theirs)]
    counts = {"identical": 0, "metadata only": 0, "reference only": len(theirs - mine)}
    for name in sorted(mine & theirs):
        a, b = results / name, reference / name
        if a.read_bytes() == b.read_bytes():
            counts["identical"] += 1
        elif a.suffix in (".png", ".pdf") and figures_equal(a, b):
            counts["metadata only"] += 1
        else:
            problems.append(f"differs: {name}")
    return problems, counts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--log", type=Path, required=True, help="the Snakemake log of the SLURM run")
    ap.add_argument("--jobcomp", type=Path, required=True, help="SLURM's jobcomp/filetxt file")
    ap.add_argument("--squeue", type=Path, required=True, help="squeue --states=all --noheader -o '%%i|%%k' output")
    ap.add_argument("--localrules", default="", help="comma-separated declared local rules")
    ap.add_argument("results", type=Path, help="results/ of the SLURM run")
    ap.add_argument("reference", type=Path, help="results/ of a local run of the same config and code")
    args = ap.parse_args(argv)

    log = args.log.read_text(errors="replace")
    accounting = check_accounting(log, args.jobcomp.read_text(), args.squeue.read_text(),
                                  {r for r in args.localrules.split(",") if r})
    print(f"accounting: {accounting_summary(log)}: " + ("OK" if not accounting else f"{len(accounting)} problems"))
    for line in accounting:
        print(f"  {line}")
    identity, counts = compare_trees(args.results, args.reference)
    print(f"identity against {args.reference}: {counts['identical']} files byte-identical, "
          f"{counts['metadata only']} figures equal up to metadata ({counts['reference only']} files only in the "
          "reference, not compared): " + ("OK" if not identity else f"{len(identity)} problems"))
    for line in identity:
        print(f"  {line}")
    return 1 if accounting or identity else 0


if __name__ == "__main__":
    sys.exit(main())
