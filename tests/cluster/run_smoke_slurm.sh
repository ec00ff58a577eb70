#!/usr/bin/env bash
# The smoke workflow through a single-node SLURM, checked against a local smoke run.
#
#   tests/cluster/run_smoke_slurm.sh REFERENCE_RESULTS [SCRATCH]
#
# REFERENCE_RESULTS: results/ of a local run of `snakemake --cores 2 --configfile tests/config/smoke.yaml`
# with the same code (CI: results/ right after its smoke run). Brings the cluster up
# (tests/cluster/slurm_up.sh: root, installs slurm-wlm and munge if missing), copies the workflow into
# SCRATCH (default a new /tmp/wahwah-slurm-smoke.XXXXXX), runs there
#   snakemake --profile profiles/slurm --configfile tests/config/smoke.yaml <test-cluster settings>
# then checks with tests/cluster/check_slurm_run.py that every job but the declared local rules
# went through sbatch and completed (SLURM's jobcomp records, job comments) and that the outputs equal
# the reference's, and tears the cluster down. Needs the plugin: python -m pip install -e ".[cluster]".
# Exit status 0 only if the run and both checks pass; the Snakemake log stays in SCRATCH.
# WAHWAH_SLURM_FAILURES=1 then runs tests/cluster/failure_cases.sh there (jobs SLURM ends: about 3 min more).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)

if [ "${1:-}" = --inside ]; then  # the part that runs on the cluster (SLURM_CONF is set)
  cd "$SCRATCH"
  echo "run_smoke_slurm.sh: $(sinfo -V), smoke workflow through SLURM in $SCRATCH" >&2
  start=$(date +%s)
  # the test cluster has no accounting database: no account, job states from squeue (MinJobAge 1 h)
  # a job SLURM can never schedule (say, more CPUs than the node has) would wait forever: bounded
  if ! timeout "${WAHWAH_SLURM_TIMEOUT:-1800}" \
       snakemake --profile profiles/slurm --configfile tests/config/smoke.yaml --slurm-no-account \
       --slurm-status-command squeue --slurm-init-seconds-before-status-checks 5 >smoke_slurm.log 2>&1; then
    grep -A2 '^Error in rule' smoke_slurm.log >&2 || tail -n 40 smoke_slurm.log >&2
    # why SLURM ended the failed jobs (memory, time limit, cancel): their SLURM logs are kept
    find .snakemake/slurm_logs -name '*.log' -exec grep -H -i -E 'error|cancel|memory|time limit' {} + >&2 || true
    echo "run_smoke_slurm.sh: the SLURM run failed (log: $SCRATCH/smoke_slurm.log)" >&2
    exit 1
  fi
  echo "run_smoke_slurm.sh: SLURM run done in $(( $(date +%s) - start )) s" >&2
  squeue --states=all --noheader -o '%i|%k' >squeue.txt
  cp "$WAHWAH_SLURM_DIR/jobcomp.txt" jobcomp.txt
  python "$ROOT/tests/cluster/check_slurm_run.py" --log smoke_slurm.log --jobcomp jobcomp.txt \
    --squeue squeue.txt --localrules "$(cd "$ROOT/tests/cluster" && python -c \
      'import sys, workflow_rules; print(",".join(sorted(workflow_rules.localrules(sys.argv[1]))))' "$SCRATCH")" \
    results "$REFERENCE" || exit 1
  [ "${WAHWAH_SLURM_FAILURES:-0}" != 1 ] || exec "$ROOT/tests/cluster/failure_cases.sh" "$SCRATCH" "$REFERENCE"
  exit 0
fi

[ $# -ge 1 ] && [ -d "$1" ] || { echo "usage: $0 REFERENCE_RESULTS [SCRATCH]" >&2; exit 2; }
python -c 'import snakemake_executor_plugin_slurm' 2>/dev/null \
  || { echo "run_smoke_slurm.sh: no SLURM executor plugin: python -m pip install -e \".[cluster]\"" >&2; exit 2; }
export REFERENCE SCRATCH
REFERENCE=$(cd "$1" && pwd)
SCRATCH=${2:-$(mktemp -d /tmp/wahwah-slurm-smoke.XXXXXX)}
mkdir -p "$SCRATCH"
SCRATCH=$(cd "$SCRATCH" && pwd)
[ ! -e "$SCRATCH/results" ] || { echo "run_smoke_slurm.sh: $SCRATCH/results exists; give an empty folder" >&2; exit 2; }
for item in Snakefile workflow config src tests/config profiles; do
  mkdir -p "$SCRATCH/$(dirname "$item")"
  cp -r "$ROOT/$item" "$SCRATCH/$item"
done
find "$SCRATCH" -name __pycache__ -prune -exec rm -rf {} +
exec "$ROOT/tests/cluster/slurm_up.sh" bash "$ROOT/tests/cluster/run_smoke_slurm.sh" --inside
