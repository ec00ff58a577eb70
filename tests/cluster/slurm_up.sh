#!/usr/bin/env bash
# A single-node SLURM cluster for tests: munge, slurmctld and slurmd on this host, one node
# (2 CPUs, the host's real memory), one partition "standard" (the name profiles/slurm uses).
#
#   tests/cluster/slurm_up.sh [COMMAND [ARG...]]
#
# Installs slurm-wlm and munge with apt-get if they are missing (as root), writes slurm.conf and
# a munge key into a fresh state folder, starts the daemons, waits until `sinfo` shows the node
# idle, runs COMMAND with SLURM_CONF (and WAHWAH_SLURM_DIR) exported, then cancels what is left
# and stops every daemon it started (also on error or Ctrl-C), and returns COMMAND's status.
# Without COMMAND it waits until interrupted (for an interactive session in another shell:
# `export SLURM_CONF=<state>/slurm.conf`, printed at start).
#
# Made for a container without systemd or cgroup delegation: proctrack/linuxproc, task/none,
# select/cons_tres with cores and memory as consumables, memory limits enforced by
# jobacct_gather/linux (OverMemoryKill). No accounting database: accounting_storage/none, and
# every finished job is one line of jobcomp/filetxt (<state>/jobcomp.txt); finished jobs stay
# visible to `squeue --states=all` for MinJobAge = 1 h (the executor plugin's status command).
#
# slurm.conf is also linked at /etc/slurm/slurm.conf (removed at exit): the executor plugin's job
# step drops SLURM_* variables, SLURM_CONF included, before its nested `srun`, which then reads the
# default path. The script refuses to run where /etc/slurm/slurm.conf exists and is not its own link.
#
# Environment: WAHWAH_SLURM_DIR (state folder, kept; default a new /tmp/wahwah-slurm.XXXXXX, removed
# at exit unless WAHWAH_SLURM_KEEP=1), WAHWAH_SLURM_CPUS (default 2), WAHWAH_SLURM_PORT (slurmctld's
# port, slurmd uses the next; default 6817).
set -euo pipefail

[ "$(id -u)" -eq 0 ] || { echo "slurm_up.sh: must run as root (daemons, apt-get)" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null \
   || ! command -v munged >/dev/null; then
  echo "slurm_up.sh: installing slurm-wlm and munge" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

ETC_CONF=/etc/slurm/slurm.conf
if [ -e "$ETC_CONF" ] || [ -L "$ETC_CONF" ]; then
  # a link left by an earlier run of this script (dangling, or to a file with its marker) may go,
  # unless that cluster is still up
  other=$(dirname "$(readlink "$ETC_CONF" || echo /nonexistent/x)")
  if [ -L "$ETC_CONF" ] && [ -f "$other/slurmctld.pid" ] && kill -0 "$(cat "$other/slurmctld.pid")" 2>/dev/null; then
    echo "slurm_up.sh: another test cluster is up (state $other); stop it first" >&2
    exit 2
  elif [ -L "$ETC_CONF" ] && { [ ! -e "$ETC_CONF" ] || head -n 1 "$ETC_CONF" | grep -q '^# wahwah test cluster'; }; then
    rm -f "$ETC_CONF"
  else
    echo "slurm_up.sh: $ETC_CONF exists: this machine has a SLURM of its own; not touching it" >&2
    exit 2
  fi
fi

# a state folder given by WAHWAH_SLURM_DIR is kept; one made here is removed at exit
OWN_STATE=0
if [ -z "${WAHWAH_SLURM_DIR:-}" ]; then
  WAHWAH_SLURM_DIR=$(mktemp -d /tmp/wahwah-slurm.XXXXXX)
  OWN_STATE=1
fi
STATE=$WAHWAH_SLURM_DIR
mkdir -p "$STATE"/{munge,ctld,spool,log}
chmod 700 "$STATE/munge"
STATE=$(cd "$STATE" && pwd)
PORT=${WAHWAH_SLURM_PORT:-6817}
NODE=$(hostname -s)
CPUS=${WAHWAH_SLURM_CPUS:-2}
# nproc --all: plain nproc honours OMP_NUM_THREADS, which CI sets to 1
[ "$CPUS" -le "$(nproc --all)" ] || CPUS=$(nproc --all)
# the memory slurmd itself detects (the node is drained if slurm.conf claims more)
MEM=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
SOCKET=$STATE/munge/munge.socket

teardown() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -f "$STATE/slurmctld.pid" ]; then
    scancel --full --user "$(id -un)" >/dev/null 2>&1 || true
    sleep 1
  fi
  for name in slurmd slurmctld munged; do
    local pidfile=$STATE/$name.pid
    [ -f "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  [ "$(readlink "$ETC_CONF" 2>/dev/null)" != "$STATE/slurm.conf" ] || rm -f "$ETC_CONF"
  if [ "$OWN_STATE" = 0 ] || [ "${WAHWAH_SLURM_KEEP:-0}" = 1 ]; then
    echo "slurm_up.sh: cluster stopped; state kept in $STATE" >&2
  else
    rm -rf "$STATE"
    echo "slurm_up.sh: cluster stopped" >&2
  fi
  exit "$rc"
}
trap teardown EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# munge: its own key, socket and pid file in the state folder (leaves a system munged alone)
dd if=/dev/urandom of="$STATE/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$STATE/munge/munge.key"
munged --force --socket="$SOCKET" --key-file="$STATE/munge/munge.key" --pid-file="$STATE/munged.pid" \
  --log-file="$STATE/log/munged.log" --seed-file="$STATE/munge/munged.seed"

cat >"$STATE/slurm.conf" <<EOF
# wahwah test cluster (tests/cluster/slurm_up.sh); state in $STATE
ClusterName=wahwah
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=task=1
JobAcctGatherParams=OverMemoryKill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$STATE/jobcomp.txt
MinJobAge=3600
ReturnToService=2
KillWait=5
InactiveLimit=0
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=standard Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
mkdir -p "$(dirname "$ETC_CONF")"
ln -s "$STATE/slurm.conf" "$ETC_CONF"
export SLURM_CONF=$STATE/slurm.conf WAHWAH_SLURM_DIR=$STATE

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N "$NODE"
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -N -n "$NODE" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
if [ "$state" != idle ]; then
  echo "slurm_up.sh: node $NODE not idle after 60 s (state '${state:-none}'); logs in $STATE/log" >&2
  tail -n 20 "$STATE"/log/*.log >&2 || true
  exit 1
fi
echo "slurm_up.sh: $(sinfo -V) up: node $NODE ($CPUS CPUs, $MEM MB), partition standard;" \
     "export SLURM_CONF=$SLURM_CONF" >&2

if [ $# -gt 0 ]; then
  set +e
  "$@"
  rc=$?
  set -e
  exit "$rc"
fi
echo "slurm_up.sh: waiting; Ctrl-C stops the cluster" >&2
while :; do sleep 3600; done
