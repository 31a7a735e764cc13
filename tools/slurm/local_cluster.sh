#!/usr/bin/env bash
# A throw-away single-node Slurm cluster (munged, slurmctld, slurmd) on this
# machine, without systemd: what the Slurm launcher's test submits to, and a
# way to try `bazel run //experiments:slurm` before a real cluster.
# Needs root and Debian's slurm-wlm and munge (tools/setup.sh installs them).
#
#   tools/slurm/local_cluster.sh start     # prints `export SLURM_CONF=...`
#   eval "$(tools/slurm/local_cluster.sh env)"; sinfo; squeue
#   tools/slurm/local_cluster.sh stop      # cancels jobs, stops what start started
#
# Everything lives under AIO_SLURM_DIR (default /tmp/aio-slurm; keep it short:
# munge's socket path must fit a Unix socket name). AIO_SLURM_PORT (default
# 16817) is slurmctld's port, slurmd takes the next one. Daemons are stopped by
# the pids they recorded, job processes by the SLURM_CONF in their
# environment: nothing this script did not start is touched.
set -u

DIR=${AIO_SLURM_DIR:-/tmp/aio-slurm}
PORT=${AIO_SLURM_PORT:-16817}
CONF=$DIR/etc/slurm.conf
SOCKET=$DIR/munge/socket

say() { echo "local_cluster: $*" >&2; }

# The pid a daemon recorded, if that process is alive and is that daemon.
daemon_pid() {
  local pid comm state
  pid=$(cat "$DIR/run/$1.pid" 2>/dev/null) || return 1
  [[ "$pid" =~ ^[0-9]+$ ]] || return 1
  comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
  [ "$comm" = "$1" ] || return 1
  state=$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null)
  [ "$state" != Z ]
}

node_state() { SLURM_CONF=$CONF sinfo -h -n localhost -o %T 2>/dev/null; }

write_conf() {
  local hardware
  # CPUs, sockets, cores and memory exactly as slurmd sees them, or the node
  # is drained for a mismatch.
  hardware=$(slurmd -C | head -1 | cut -d' ' -f2-) || return 1
  cat > "$CONF" <<EOF
ClusterName=aio-local
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCKET
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=100000
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

# spawn NAME COMMAND...: a foreground-mode daemon, detached, until it has
# written its pid file.
spawn() {
  local name=$1 i
  shift
  SLURM_CONF=$CONF setsid "$@" < /dev/null > "$DIR/log/$name.out" 2>&1 &
  for i in $(seq 100); do
    daemon_pid "$name" && return 0
    sleep 0.1
  done
  say "$name did not start; $DIR/log/$name.out says:"
  tail -n 20 "$DIR/log/$name.out" >&2
  return 1
}

start() {
  local i state
  [ "$(id -u)" -eq 0 ] || { say "must run as root"; return 1; }
  for tool in munged mungekey slurmctld slurmd sinfo sbatch; do
    command -v $tool > /dev/null ||
      { say "$tool missing: apt-get install -y --no-install-recommends slurm-wlm munge"; return 1; }
  done
  stop > /dev/null 2>&1  # whatever a previous start left behind
  rm -rf "$DIR/state" "$DIR/spool" "$DIR/run" "$DIR/log"
  # munged wants its socket's folder open to all, its key readable by root only.
  mkdir -p "$DIR/etc" "$DIR/state" "$DIR/spool" "$DIR/run" "$DIR/log" "$DIR/munge/key"
  chmod 0755 "$DIR" "$DIR/munge"
  chmod 0700 "$DIR/munge/key"
  if [ ! -s "$DIR/munge/key/munge.key" ]; then
    mungekey --create --bits=1024 --keyfile="$DIR/munge/key/munge.key" || return 1
  fi
  chmod 0600 "$DIR/munge/key/munge.key"
  write_conf || return 1
  spawn munged munged --foreground --key-file="$DIR/munge/key/munge.key" \
    --socket="$SOCKET" --pid-file="$DIR/run/munged.pid" \
    --log-file="$DIR/log/munged.log" --seed-file="$DIR/munge/seed" || return 1
  for i in $(seq 50); do [ -S "$SOCKET" ] && break; sleep 0.1; done
  spawn slurmctld slurmctld -D -f "$CONF" || { stop; return 1; }
  spawn slurmd slurmd -D -N localhost -f "$CONF" || { stop; return 1; }
  for i in $(seq 300); do
    state=$(node_state)
    [ "$state" = idle ] && break
    sleep 0.1
  done
  if [ "$state" != idle ]; then
    say "node not idle (state '$state'); logs in $DIR/log"
    tail -n 10 "$DIR/log/slurmctld.log" "$DIR/log/slurmd.log" >&2
    stop
    return 1
  fi
  say "up: node localhost idle, ports $PORT/$((PORT + 1)), state in $DIR"
  echo "export SLURM_CONF=$CONF"
}

stop_daemon() {
  local pid i
  daemon_pid "$1" || return 0
  pid=$(cat "$DIR/run/$1.pid")
  kill -TERM "$pid" 2> /dev/null
  for i in $(seq 100); do daemon_pid "$1" || return 0; sleep 0.1; done
  kill -KILL "$pid" 2> /dev/null
}

# Processes started for this cluster's jobs: slurmstepd, which inherits our
# SLURM_CONF from slurmd, and job processes, which carry it with a
# SLURM_JOB_ID. Never this shell or its ancestors, nor a user's shell that
# merely exported SLURM_CONF (it has no SLURM_JOB_ID).
job_pids() {
  local self=" " p=$BASHPID env vars comm
  while [ -n "$p" ] && [ "$p" -gt 1 ]; do
    self="$self$p "
    p=$(awk '{print $4}' "/proc/$p/stat" 2> /dev/null)
  done
  for env in /proc/[0-9]*/environ; do
    p=${env#/proc/}
    p=${p%/environ}
    case "$self" in *" $p "*) continue ;; esac
    vars=$( { tr '\0' '\n' < "$env"; } 2> /dev/null) || continue
    grep -qxF "SLURM_CONF=$CONF" <<< "$vars" || continue
    comm=$(cat "/proc/$p/comm" 2> /dev/null)
    if [ "$comm" = slurmstepd ] || grep -q '^SLURM_JOB_ID=' <<< "$vars"; then
      echo "$p"
    fi
  done
}

stop() {
  local jobs pids
  if daemon_pid slurmctld; then
    jobs=$(SLURM_CONF=$CONF squeue -h -o %A 2> /dev/null | sort -u)
    [ -n "$jobs" ] && SLURM_CONF=$CONF scancel $jobs 2> /dev/null
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
  pids=$(job_pids)
  [ -n "$pids" ] && kill -KILL $pids 2> /dev/null
  rm -f "$DIR/run/"*.pid
  say "stopped"
  return 0
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$CONF" ;;
  status)
    for d in munged slurmctld slurmd; do
      daemon_pid $d && echo "$d running" || echo "$d not running"
    done
    echo "node: $(node_state)" ;;
  *) echo "usage: $0 start|stop|status|env" >&2; exit 2 ;;
esac
