#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# A single-node Slurm on this machine (Debian 12, no systemd, no cgroups needed) for the
# launcher's test: munged, slurmctld and slurmd on localhost with every file of theirs in DIR, so
# that nothing of the machine's own (/etc/slurm, /run/munge, /var) is touched or needed.
#
#   single_node.sh start DIR   start the three daemons; SLURM_CONF=DIR/slurm.conf talks to them
#   single_node.sh stop DIR    stop every daemon start recorded in DIR/daemons (also half-started ones)
#
# As root the daemons run as today's CI has them: munged as the munge user with the machine's key,
# slurmctld and slurmd as root. As anyone else all three run as the invoking user: munged with a
# key of its own made in DIR, SlurmUser and SlurmdUser the user (its jobs, the only ones, run as
# it). start exits 77 with one line "single_node.sh: cannot host a cluster here: WHY" where the
# machine cannot host one at all (no munge or Slurm binaries, no free port pair, slurmd stopped
# by a missing cgroup hierarchy); it exits 1, with the daemons' logs on stderr, on any other
# failure, e.g. a node not idle within 30 s. stop is always safe to call (a trap's).
set -u

# munged, slurmctld and slurmd are in /usr/sbin, which an ordinary user's PATH on Debian leaves out.
PATH=$PATH:/usr/sbin:/sbin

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
    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel --full --user="$(id -un)" 2>/dev/null || true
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

# Waits for a daemon's pid file and keeps its pid in DIR/daemons; false when none came in 10 s.
record() {
  local name=$1 pidfile=$2
  for _ in $(seq 100); do [ -s "$pidfile" ] && break; sleep 0.1; done
  [ -s "$pidfile" ] || return 1
  echo "$name $(cat "$pidfile")" >> "$dir/daemons"
}

# The machine cannot host a cluster: one line, whatever started is stopped, exit 77 (the test's
# SKIP_RETURN_CODE).
cannot_host() {
  echo "single_node.sh: cannot host a cluster here: $*"
  stop
  exit 77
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
# (The listening sockets from /proc/net/tcp and tcp6, state 0A, their ports in hex.)
free_ports() {
  local p listening
  listening=$(awk '$4 == "0A" { split($2, a, ":"); print a[2] }' /proc/net/tcp /proc/net/tcp6 2>/dev/null |
    while read -r hex; do echo $((16#$hex)); done)
  for p in $(seq 16817 2 16997); do
    if ! grep -qx "$p" <<<"$listening" && ! grep -qx "$((p + 1))" <<<"$listening"; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

start() {
  local tool user
  for tool in munged munge unmunge slurmctld slurmd sinfo squeue scancel sbatch; do
    command -v $tool >/dev/null || cannot_host "$tool not found (apt-get install slurm-wlm munge)"
  done
  [ ! -s "$dir/daemons" ] || { echo "single_node.sh: $dir has a cluster already (stop it first)" >&2; exit 1; }
  local port
  port=$(free_ports) || cannot_host "no free port pair in 16817..16998 for slurmctld and slurmd"
  mkdir -p "$dir"/munge "$dir"/state "$dir"/spool || { echo "single_node.sh: cannot create $dir" >&2; exit 1; }
  # munged refuses folders others can write to and wants its socket's folder searchable by all.
  chmod 0755 "$dir" "$dir"/munge
  local munged=(munged --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid"
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed")
  if [ "$(id -u)" = 0 ]; then
    # munged as the munge user with the machine's key (/etc/munge/munge.key), as the packages set
    # it up; slurmd as root runs each job as its submitter.
    user=root
    chown munge:munge "$dir"/munge
    su -s /bin/sh munge -c "$(printf '%q ' "${munged[@]}")" \
      || fail "munged did not start (the munge user must be able to reach $dir: every folder above it searchable)"
  else
    # Everything as the invoking user: munged with a key of its own, which only this cluster's
    # daemons and clients (SLURM_CONF's AuthInfo socket) ever see.
    user=$(id -un)
    (umask 077 && head -c 1024 /dev/urandom > "$dir/munge/munge.key") || fail "cannot write $dir/munge/munge.key"
    "${munged[@]}" --key-file="$dir/munge/munge.key" || fail "munged did not start as $user"
  fi
  record munged "$dir/munge/munged.pid" || fail "munged left no pid file $dir/munge/munged.pid"
  ln -sf "$dir/munge/munged.log" "$dir/munged.log"
  munge --socket="$dir/munge/munge.socket" -n | unmunge --socket="$dir/munge/munge.socket" >/dev/null \
    || fail "munge cannot encode and decode a credential"

  local host cpus mem
  host=$(hostname -s)
  cpus=$(slurmd -C | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p')
  mem=$(slurmd -C | sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p')
  # slurmd refuses a node whose RealMemory is above what it measures at registration.
  cat > "$dir/slurm.conf" <<CONF
ClusterName=emocosim
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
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
  record slurmctld "$dir/slurmctld.pid" || fail "slurmctld left no pid file $dir/slurmctld.pid"
  if ! { slurmd -f "$SLURM_CONF" && record slurmd "$dir/slurmd.pid"; }; then
    # Slurm 22.05's slurmd initialises its cgroup plugin even with proctrack/linuxproc and
    # task/none, and stops where /sys/fs/cgroup holds no hierarchy (a chroot, some containers).
    local why
    why=$(grep -m1 -i 'cgroup' "$dir/slurmd.log" 2>/dev/null)
    [ -z "$why" ] || cannot_host "slurmd stopped: ${why#*error: }"
    fail "slurmd did not start or left no pid file $dir/slurmd.pid"
  fi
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
