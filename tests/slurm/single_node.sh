#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# A single-node Slurm on this machine (Debian 12, no systemd, no cgroup hierarchy, as root) for
# the launcher's test: munged, slurmctld and slurmd on localhost with every file of theirs in DIR,
# so that nothing of the machine's own (/etc/slurm, /run/munge) is touched or needed.
#
#   single_node.sh start DIR   start the three daemons; SLURM_CONF=DIR/slurm.conf talks to them
#   single_node.sh stop DIR    stop every daemon start recorded in DIR/daemons (also half-started ones)
#
# start fails, with the daemons' logs on stderr, when the node is not idle within 30 s; stop is
# always safe to call (a trap's).
set -u

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$2

# By pid only: other engineers' daemons on this machine carry the same names. The pids are kept
# in DIR/daemons as each daemon starts, since slurmctld and slurmd remove their own pid files as
# soon as they are told to stop, before they have.
stop() {
  local name pid
  # A test that failed mid-run leaves tasks behind, whose steps would outlive slurmd.
  if [ -f "$dir/slurm.conf" ] && grep -q '^slurmctld ' "$dir/daemons" 2>/dev/null; then
    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel --full --user=root 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$(SLURM_CONF="$dir/slurm.conf" timeout 5 squeue -h 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  [ -f "$dir/daemons" ] || return 0
  # slurmd first, munged last: each one's shutdown talks to the next.
  tac "$dir/daemons" | while read -r name pid; do
    case $pid in ''|*[!0-9]*) continue ;; esac
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null && echo "single_node.sh: $name (pid $pid) killed after 10 s" >&2
  done
  return 0
}

# Waits for a daemon's pid file and keeps its pid in DIR/daemons.
record() {
  local name=$1 pidfile=$2
  for _ in $(seq 100); do [ -s "$pidfile" ] && break; sleep 0.1; done
  [ -s "$pidfile" ] || fail "$name left no pid file $pidfile"
  echo "$name $(cat "$pidfile")" >> "$dir/daemons"
}

fail() {
  echo "single_node.sh: $*" >&2
  for log in "$dir"/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [ -f "$log" ] && { echo "== $log (last 20 lines)" >&2; tail -20 "$log" >&2; }
  done
  stop
  exit 1
}

# Two consecutive ports nobody listens on: another engineer's cluster may hold Slurm's defaults.
free_ports() {
  local p listening
  listening=$(ss -Hltn 2>/dev/null | awk '{print $4}' | sed 's/.*://')
  for p in $(seq 16817 2 16997); do
    if ! grep -qx "$p" <<<"$listening" && ! grep -qx "$((p + 1))" <<<"$listening"; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

start() {
  for tool in munged slurmctld slurmd sinfo; do
    command -v $tool >/dev/null || { echo "single_node.sh: $tool not found (apt-get install slurm-wlm munge)" >&2; exit 1; }
  done
  [ "$(id -u)" = 0 ] || { echo "single_node.sh: must run as root (slurmd runs jobs as their users, munged as munge)" >&2; exit 1; }
  [ ! -s "$dir/daemons" ] || { echo "single_node.sh: $dir has a cluster already (stop it first)" >&2; exit 1; }
  mkdir -p "$dir"/munge "$dir"/state "$dir"/spool
  # munged runs as the munge user, refuses folders others can write to and wants its socket's
  # folder searchable by all.
  chmod 0755 "$dir"
  chown munge:munge "$dir"/munge
  chmod 0755 "$dir"/munge
  su -s /bin/sh munge -c "munged --socket='$dir/munge/munge.socket' --pid-file='$dir/munge/munged.pid' \
      --log-file='$dir/munge/munged.log' --seed-file='$dir/munge/munged.seed'" \
    || fail "munged did not start (the munge user must be able to reach $dir: every folder above it searchable)"
  record munged "$dir/munge/munged.pid"
  ln -sf "$dir/munge/munged.log" "$dir/munged.log"
  munge --socket="$dir/munge/munge.socket" -n | unmunge --socket="$dir/munge/munge.socket" >/dev/null \
    || fail "munge cannot encode and decode a credential"

  local host cpus mem port
  host=$(hostname -s)
  cpus=$(slurmd -C | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p')
  mem=$(slurmd -C | sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p')
  port=$(free_ports) || fail "no free port pair for slurmctld and slurmd"
  # slurmd refuses a node whose RealMemory is above what it measures at registration.
  cat > "$dir/slurm.conf" <<CONF
ClusterName=emocosim
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# By default a freed CPU waits up to 3 s for the next batch task (a pass at most every 2 s): the
# test's tasks take a tenth of that.
SchedulerParameters=sched_min_interval=100000,batch_sched_delay=0
ReturnToService=2
MpiDefault=none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MaxArraySize=10001
NodeName=$host CPUs=$cpus RealMemory=$((mem * 9 / 10)) State=UNKNOWN
PartitionName=emo Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
  record slurmctld "$dir/slurmctld.pid"
  slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
  record slurmd "$dir/slurmd.pid"
  for _ in $(seq 60); do
    if sinfo -h -N -o '%T' 2>/dev/null | grep -qx idle; then
      echo "single_node.sh: node $host idle, partition emo (SLURM_CONF=$SLURM_CONF)"
      return 0
    fi
    sleep 0.5
  done
  fail "node $host not idle within 30 s (sinfo: $(sinfo -h -N -o '%T %E' 2>&1))"
}

case $action in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
