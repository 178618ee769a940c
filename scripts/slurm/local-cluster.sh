#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying the cluster pipeline and for
# tests/cluster/slurm_test.sh (docs/cluster.md). Needs root and Debian's slurmctld,
# slurmd, slurm-client and munge (scripts/install-deps.sh --slurm installs them).
#   scripts/slurm/local-cluster.sh start DIR   # prints: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm/local-cluster.sh stop DIR    # stops the daemons it started (by pid)
# Everything lives under DIR: a fresh munge key, munged (as user munge), slurmctld and
# slurmd (as root, SlurmUser=root), state, spool and logs; one node with this
# machine's CPUs, proctrack/linuxproc, no cgroups. Exit 2 when the daemons cannot start.
set -euo pipefail
cmd=${1:-}
D=${2:-}
[ -n "$cmd" ] && [ -n "$D" ] || { echo "usage: $0 start|stop DIR" >&2; exit 64; }

stop() {
  for p in slurmd slurmctld munged; do
    f="$D/$p.pid"
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    if kill "$pid" 2>/dev/null; then
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$f"
  done
}

wait_for() {  # wait_for SECONDS CMD...: until CMD succeeds
  local t=$1; shift
  for _ in $(seq $((t * 10))); do "$@" > /dev/null 2>&1 && return 0; sleep 0.1; done
  return 1
}

fail() {
  echo "local-cluster: $*" >&2
  for log in munged.log slurmctld.log slurmd.log; do
    [ -s "$D/$log" ] && { echo "--- $D/$log (last lines)" >&2; tail -n 5 "$D/$log" >&2; }
  done
  stop
  exit 2
}

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'
}

start() {
  [ "$(id -u)" = 0 ] || fail "needs root (slurmctld and slurmd run as root here)"
  for b in munged mungekey slurmctld slurmd sbatch; do
    command -v "$b" > /dev/null || fail "$b is not installed (scripts/install-deps.sh --slurm)"
  done
  getent passwd munge > /dev/null || fail "no user munge (Debian's munge package creates it)"
  mkdir -p "$D"
  D=$(cd "$D" && pwd)
  stop
  rm -rf "$D/munge" "$D/state" "$D/spool"
  mkdir -p "$D/munge" "$D/state" "$D/spool"
  chmod 0755 "$D"
  chown munge: "$D/munge"
  chmod 0700 "$D/munge"
  mungekey -c -f -k "$D/munge/munge.key" > /dev/null 2>&1 || fail "mungekey failed"
  chown munge: "$D/munge/munge.key"
  chmod 0600 "$D/munge/munge.key"
  local sock="$D/munge/munge.socket"
  # munged daemonises; it writes its own pid file
  runuser -u munge -- munged --force --key-file="$D/munge/munge.key" --socket="$sock" \
    --pid-file="$D/munge/munged.pid" --log-file="$D/munge/munged.log" \
    --seed-file="$D/munge/munged.seed" || fail "munged did not start"
  wait_for 10 test -s "$D/munge/munged.pid" || fail "munged wrote no pid file"
  cp "$D/munge/munged.pid" "$D/munged.pid"
  cp -f "$D/munge/munged.log" "$D/munged.log" 2>/dev/null || true
  local host cpus mem ctld_port slurmd_port
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  cat > "$D/slurm.conf" <<CONF
# One-node cluster written by scripts/slurm/local-cluster.sh
ClusterName=lagat-local
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=600
KillWait=10
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$D/slurm.conf"
  slurmctld -i -f "$SLURM_CONF" || fail "slurmctld did not start"
  wait_for 20 scontrol ping || fail "slurmctld does not answer"
  slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
  wait_for 30 sh -c "sinfo -h -o %t | grep -Eq '^(idle|mix|alloc)'" || fail "the node did not come up"
  echo "export SLURM_CONF=$SLURM_CONF"
}

case "$cmd" in
  start) start ;;
  stop) [ -d "$D" ] && stop ;;
  *) echo "usage: $0 start|stop DIR" >&2; exit 64 ;;
esac
