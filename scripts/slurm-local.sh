#!/usr/bin/env bash
# A one-node Slurm on this machine (munged, slurmctld, slurmd on localhost),
# for the `slurm` tests and for trying `--executor slurm` without a cluster.
#
#   scripts/slurm-local.sh start [--lease NAME]   install (setup.sh), configure, start; harmless when running
#   scripts/slurm-local.sh stop  [--lease NAME]   stop (with --lease: only when no other lease remains)
#   scripts/slurm-local.sh status                 exit 0 when the controller answers and the node is usable
#
# Leases let two test runs share the daemons: each `start --lease X` records X,
# each `stop --lease X` removes it, and the daemons stop with the last lease.
# The node line of slurm.conf is `slurmd -C` (this machine's CPUs, sockets,
# cores, threads and memory). Needs root. Exit code 77: Slurm cannot run on
# this machine (the reason is printed and kept in $STATE/why_not).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
STATE=/run/autonovi-slurm
CONF=/etc/slurm/slurm.conf
MARK="# written by autonovi scripts/slurm-local.sh"
LOCK=/run/autonovi-slurm.lock
MUNGE_PID=/run/munge/autonovi-munged.pid  # munged writes it as the munge user

cannot_run() {
  { mkdir -p "$STATE" && echo "$*" > "$STATE/why_not"; } 2>/dev/null || true  # not root: only printed
  echo "slurm-local: cannot run Slurm here: $*" >&2
  exit 77
}

alive() {  # alive PIDFILE
  [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null
}

node_name() { hostname -s; }

usable() {
  # The controller answers and the node is not down / drained.
  scontrol ping 2>/dev/null | grep -q "is UP" || return 1
  local st
  st="$(sinfo -h -n "$(node_name)" -o %T 2>/dev/null | head -n1)"
  case "$st" in
    idle*|mixed*|allocated*|completing*) return 0 ;;
    *) return 1 ;;
  esac
}

write_conf() {
  if [ -f "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    cannot_run "$CONF exists and was not written by this script (a real Slurm is configured; not touching it)"
  fi
  local node host
  node="$(slurmd -C | head -n1)"  # NodeName=<host> CPUs=.. Boards=.. ... RealMemory=..
  host="$(node_name)"
  mkdir -p /etc/slurm /var/lib/slurm/slurmctld /var/lib/slurm/slurmd /var/log/slurm "$STATE"
  local tmp="$CONF.tmp"
  cat > "$tmp" <<EOF
$MARK
# One node on localhost. Accounting, cgroups and task affinity are off
# (proctrack/linuxproc, task/none) so that it runs in containers too.
ClusterName=autonovi-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
MinJobAge=60
MaxArraySize=100001
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$tmp" "$CONF"
}

start_munge() {
  if alive "$MUNGE_PID"; then return 0; fi
  if [ ! -s /etc/munge/munge.key ]; then
    if command -v mungekey >/dev/null; then mungekey --create --force >/dev/null 2>&1 || true; fi
    chown munge:munge /etc/munge/munge.key 2>/dev/null || true
    chmod 0400 /etc/munge/munge.key 2>/dev/null || true
  fi
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge 2>/dev/null || true
  # Started as the munge user (the key and the socket belong to it).
  rm -f "$MUNGE_PID"
  if ! runuser -u munge -- /usr/sbin/munged --pid-file="$MUNGE_PID" >"$STATE/munged.out" 2>&1 9>&-; then
    cannot_run "munged does not start: $(tail -n 3 "$STATE/munged.out" | tr '\n' ' ')"
  fi
  local i
  for i in $(seq 1 50); do alive "$MUNGE_PID" && break; sleep 0.1; done
  munge -n | unmunge >/dev/null 2>&1 || cannot_run "munge does not authenticate (munge -n | unmunge fails)"
}

do_start() {
  local lease="${1:-}"
  [ "$(id -u)" -eq 0 ] || cannot_run "starting the daemons needs root (run: sudo $0 start)"
  mkdir -p "$STATE/leases"
  exec 9>"$LOCK"
  flock 9
  [ -n "$lease" ] && echo "$lease" > "$STATE/leases/$(echo "$lease" | md5sum | cut -c1-16)"
  if usable && alive "$STATE/slurmctld.pid" && alive "$STATE/slurmd.pid"; then
    echo "slurm-local: already running (node $(node_name))"
    return 0
  fi
  "$ROOT/scripts/setup.sh" || cannot_run "scripts/setup.sh could not install slurm-wlm and munge"
  command -v slurmd >/dev/null && command -v slurmctld >/dev/null || cannot_run "slurmd / slurmctld missing after setup.sh"
  rm -f "$STATE/why_not"
  write_conf
  start_munge
  if ! alive "$STATE/slurmctld.pid"; then
    slurmctld >"$STATE/slurmctld.out" 2>&1 9>&- || cannot_run "slurmctld does not start: $(tail -n 5 /var/log/slurm/slurmctld.log 2>/dev/null | tr '\n' ' ')"
  fi
  if ! alive "$STATE/slurmd.pid"; then
    slurmd >"$STATE/slurmd.out" 2>&1 9>&- || cannot_run "slurmd does not start: $(tail -n 5 /var/log/slurm/slurmd.log 2>/dev/null | tr '\n' ' ')"
  fi
  local i
  for i in $(seq 1 60); do
    if usable; then
      echo "slurm-local: running (node $(node_name): $(sinfo -h -o '%c CPUs, %m MB' | head -n1))"
      return 0
    fi
    # A node left down by an earlier run of the daemons: bring it back.
    if [ "$i" -eq 10 ]; then scontrol update nodename="$(node_name)" state=resume >/dev/null 2>&1 || true; fi
    sleep 0.5
  done
  if ! alive "$STATE/slurmd.pid"; then
    cannot_run "slurmd exited: $(tail -n 5 /var/log/slurm/slurmd.log 2>/dev/null | tr '\n' ' ')"
  fi
  echo "slurm-local: the daemons run but the node is not usable:" >&2
  sinfo >&2 || true
  tail -n 20 /var/log/slurm/slurmctld.log /var/log/slurm/slurmd.log >&2 || true
  exit 1
}

stop_pid() {  # stop_pid PIDFILE
  if alive "$1"; then
    local pid i
    pid="$(cat "$1")"
    kill "$pid" 2>/dev/null || true
    for i in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$1"
}

do_stop() {
  local lease="${1:-}"
  mkdir -p "$STATE/leases"
  exec 9>"$LOCK"
  flock 9
  if [ -n "$lease" ]; then
    rm -f "$STATE/leases/$(echo "$lease" | md5sum | cut -c1-16)"
    if [ -n "$(ls -A "$STATE/leases")" ]; then
      echo "slurm-local: left running for: $(cat "$STATE"/leases/* | tr '\n' ' ')"
      return 0
    fi
  else
    rm -f "$STATE"/leases/*
  fi
  stop_pid "$STATE/slurmd.pid"
  stop_pid "$STATE/slurmctld.pid"
  stop_pid "$MUNGE_PID"
  echo "slurm-local: stopped"
}

cmd="${1:-}"
shift || true
lease=""
if [ "${1:-}" = "--lease" ]; then lease="${2:?--lease needs a name}"; fi
case "$cmd" in
  start) do_start "$lease" ;;
  stop) do_stop "$lease" ;;
  status)
    if usable; then sinfo; exit 0; fi
    [ -s "$STATE/why_not" ] && echo "slurm-local: $(cat "$STATE/why_not")" >&2
    exit 1 ;;
  *) echo "usage: $0 start|stop [--lease NAME] | status" >&2; exit 2 ;;
esac
