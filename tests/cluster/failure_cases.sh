#!/usr/bin/env bash
# Jobs that SLURM ends, on the test cluster: the run names the rule and why, leaves no partial
# output, and the same command again completes with the reference's bytes.
#
#   tests/cluster/slurm_up.sh tests/cluster/failure_cases.sh SCRATCH REFERENCE
#
# SCRATCH: a finished smoke run through SLURM (run_smoke_slurm.sh's folder); REFERENCE: the local
# smoke run's results/. Two cases on the two Fig. S3 landscape jobs (about a minute each):
#   1. memory limit too low: --set-resources landscape:mem_mb=100 (less than Snakemake alone needs),
#   2. scancel of a running job.
# Prints what happened; exits 1 if any expectation fails.
set -uo pipefail
SCRATCH=$1 REFERENCE=$2
cd "$SCRATCH"
SM=(snakemake --profile profiles/slurm --configfile tests/config/smoke.yaml --slurm-no-account
    --slurm-status-command squeue --slurm-init-seconds-before-status-checks 5)
A=results/landscape/bias1_tg16_pi.npz B=results/landscape/bias1_tg16_pi2.npz
failed=0
expect() {  # expect DESCRIPTION COMMAND...
  if "${@:2}"; then echo "  ok: $1"; else echo "  FAILED: $1"; failed=1; fi
}
no_partial() {  # no output of the ended job and no temporary file of an atomic write
  [ ! -e "$1" ] && ! ls -A "$(dirname "$1")" | grep -q "^\.$(basename "$1")\."
}

echo "case 1: memory limit too low (landscape mem_mb=100)"
rm -f "$A" "$B"
"${SM[@]}" "$A" --set-resources landscape:mem_mb=100 >failure_memory.log 2>&1
expect "the run fails" test $? -ne 0
expect "it names SLURM's state" grep -q "SLURM-job '[0-9]*' failed, SLURM status is: 'FAILED'" failure_memory.log
expect "... of rule landscape" grep -q '^Error in rule landscape:' failure_memory.log
expect "the SLURM log says why" grep -rqs 'Exceeded job memory limit' .snakemake/slurm_logs/rule_landscape
expect "no partial output" no_partial "$A"
"${SM[@]}" "$A" >failure_memory_rerun.log 2>&1
expect "the rerun completes" test $? -eq 0
expect "with the reference's bytes" cmp -s "$A" "$REFERENCE/${A#results/}"

echo "case 2: scancel of a running landscape job"
rm -f "$A" "$B"
"${SM[@]}" "$A" "$B" >failure_cancel.log 2>&1 &
pid=$!
job=""
for _ in $(seq 300); do
  job=$(squeue -h -t R -o '%i %k' | awk '$2 ~ /^rule_landscape_wildcards_1_16_pi2$/ {print $1}')
  [ -n "$job" ] && break
  sleep 1
done
sleep 5
scancel "$job"
wait "$pid"
expect "the run fails" test $? -ne 0
expect "it names SLURM's state" grep -q "SLURM-job '$job' failed, SLURM status is: 'CANCELLED'" failure_cancel.log
expect "... of rule landscape" grep -q '^Error in rule landscape:' failure_cancel.log
expect "the SLURM log says why" grep -rqs "JOB $job ON .* CANCELLED AT" .snakemake/slurm_logs/rule_landscape
expect "no partial output" no_partial "$B"
"${SM[@]}" "$A" "$B" >failure_cancel_rerun.log 2>&1
expect "the rerun completes" test $? -eq 0
for f in "$A" "$B"; do expect "$f has the reference's bytes" cmp -s "$f" "$REFERENCE/${f#results/}"; done
exit "$failed"
