#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, everything under one directory: for the Slurm test
# (tests/bench/slurm_test.cc), the scale-out measurements (docs/scale-out.md) and trying `locobench slurm` out.
#   scripts/local_slurm.sh start DIR [CPUS]   munged, slurmctld, slurmd as root; prints SLURM_CONF=DIR/slurm.conf
#   scripts/local_slurm.sh stop DIR           cancels what is queued, stops the three daemons by their pid files
# Debian 12's munge and slurm-wlm (22.05). The munge key and socket, slurm.conf, state, spool, logs and pid files all
# live in DIR, on ports free at start, so that it touches nothing of a system Slurm and two can run side by side.
# Clients (sbatch, squeue, ...) reach it with SLURM_CONF=DIR/slurm.conf in their environment.
set -euo pipefail

usage() { echo "usage: $0 start DIR [CPUS] | stop DIR" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
mode="$1"
dir="$(mkdir -p "$2" && cd "$2" && pwd)"
cpus="${3:-$(nproc)}"
node=loconode
export SLURM_CONF="$dir/slurm.conf"
export PATH="$PATH:/usr/sbin:/sbin"

fail() {
  echo "local_slurm: $*" >&2
  for log in "$dir/munge/munged.log" "$dir/slurmctld.log" "$dir/slurmd.log"; do
    [[ -f "$log" ]] && { echo "--- end of $log" >&2; tail -n 20 "$log" >&2; }
  done
  exit 1
}

stop_pid_file() {
  local file="$1" pid
  [[ -f "$file" ]] || return 0
  pid="$(cat "$file")"
  [[ "$pid" =~ ^[0-9]+$ ]] && ((pid > 1)) || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
}

if [[ "$mode" == stop ]]; then
  if [[ -f "$dir/slurmctld.pid" ]] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    scancel --quiet --full --user=root 2>/dev/null || true
    for _ in $(seq 50); do [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] && break; sleep 0.1; done
  fi
  # slurmd before slurmctld (it reports to it), munged last (both authenticate through it).
  stop_pid_file "$dir/slurmd.pid"
  stop_pid_file "$dir/slurmctld.pid"
  stop_pid_file "$dir/munge/munged.pid"
  exit 0
fi
[[ "$mode" == start ]] || usage

[[ $(id -u) == 0 ]] || fail "must run as root (munged and slurmd run as root here)"
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$tool" >/dev/null || fail "$tool is not installed: apt-get install slurm-wlm munge (scripts/setup.sh does)"
done

# munged wants every directory above its socket traversable by all, its key directory private.
mkdir -p "$dir/munge" "$dir/munge-key" "$dir/state" "$dir/spool"
for d in "$dir" "$dir/munge"; do chmod go+x "$d"; done
parent="$(dirname "$dir")"
while [[ "$parent" != / ]]; do
  (( (8#$(stat -c %a "$parent") & 8#011) == 8#011 )) ||
    fail "$parent is not searchable by group and others (chmod go+x): munged refuses a socket below it"
  parent="$(dirname "$parent")"
done
chmod 700 "$dir/munge-key"
[[ -f "$dir/munge-key/munge.key" ]] || mungekey -c -k "$dir/munge-key/munge.key"
munged --key-file="$dir/munge-key/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" || fail "munged did not start"

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host="$(hostname)"
cat >"$SLURM_CONF" <<CONF
ClusterName=locobench
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# No cgroups in a container: processes tracked by parentage, no task binding, no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
NodeName=$node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=locobench Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N "$node" || fail "slurmd did not start"
for _ in $(seq 150); do
  [[ "$(sinfo -h -n "$node" -o %T 2>/dev/null)" == idle ]] && { echo "SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.2
done
fail "node $node did not become idle within 30 s (sinfo: $(sinfo -h -n "$node" -o %T 2>&1))"
