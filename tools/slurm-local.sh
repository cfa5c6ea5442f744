#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for trying `lantern farm` and for its tests:
# munge, slurmctld and one slurmd on loopback, with a configuration, keys, state and logs in
# a private folder (LANTERN_SLURM_DIR, default /tmp/lantern-slurm-$UID), as many CPUs as
# the machine has, one partition "lantern". Nothing outside that folder is touched; no
# system service is started. tools/setup.sh installs the packages (slurmctld, slurmd,
# slurm-client, munge: Debian 12's Slurm 22.05).
#
# Usage: tools/slurm-local.sh up|down|status|env
#   up      start the daemons (if not running) and wait until the node takes jobs
#   down    stop them and wait until they are gone
#   status  say whether they run (exit 0 when the node is up)
#   env     print `export SLURM_CONF=...`, for eval: clients (sbatch, squeue, lantern farm)
#           find the cluster through it
#
# LANTERN_SLURM_GPUS=N gives the node N stand-in GPUs (gres "gpu", as root only: each is a
# character device like /dev/null in the folder), so that `lantern farm --gpus-per-task`
# can be tried where there is no GPU: Slurm hands them out and sets CUDA_VISIBLE_DEVICES as
# it would for real ones.
set -euo pipefail

dir=${LANTERN_SLURM_DIR:-/tmp/lantern-slurm-$(id -u)}
conf=$dir/slurm.conf
node=$(hostname -s)

die() {
  echo "slurm-local: $*" >&2
  exit 1
}

need() {
  for c in "$@"; do
    command -v "$c" >/dev/null 2>&1 || [ -x "/usr/sbin/$c" ] ||
      die "$c is missing (tools/setup.sh installs slurmctld, slurmd, slurm-client and munge)"
  done
}

bin() { command -v "$1" 2>/dev/null || echo "/usr/sbin/$1"; }

# A free TCP port on loopback, from the kernel.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_config() {
  mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
  chmod 700 "$dir" "$dir/munge"
  if [ ! -f "$dir/munge/munge.key" ]; then
    head -c 1024 /dev/urandom >"$dir/munge/munge.key"
    chmod 400 "$dir/munge/munge.key"
  fi
  local cpus mem user gres="" gpus=${LANTERN_SLURM_GPUS:-0}
  rm -f "$dir/gres.conf"
  if [ "$gpus" -gt 0 ]; then
    [ "$(id -u)" -eq 0 ] || die "LANTERN_SLURM_GPUS needs root (its stand-in GPUs are device files)"
    for i in $(seq 0 $((gpus - 1))); do
      [ -c "$dir/gpu$i" ] || mknod "$dir/gpu$i" c 1 3
    done
    echo "NodeName=$node Name=gpu File=$dir/gpu[0-$((gpus - 1))]" >"$dir/gres.conf"
    gres="Gres=gpu:$gpus"
  fi
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
  user=$(id -un)
  cat >"$conf" <<EOF
# Written by tools/slurm-local.sh: a one-node cluster on loopback.
ClusterName=lantern
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Start jobs as soon as they are submitted or others end (a one-node cluster for short tasks).
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0,default_queue_depth=1000
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
# Requeued tasks may start again at once.
MinJobAge=30
KillWait=5
GresTypes=gpu
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem $gres State=UNKNOWN
PartitionName=lantern Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
}

node_up() {
  local state
  state=$(SLURM_CONF=$conf sinfo -h -n "$node" -o %T 2>/dev/null | head -1) || return 1
  case $state in idle* | mixed* | alloc* | allocated*) return 0 ;; *) return 1 ;; esac
}

up() {
  need munged slurmctld slurmd sinfo
  [ -f "$conf" ] && alive "$dir/slurmctld.pid" || write_config
  if ! alive "$dir/munge/munged.pid"; then
    "$(bin munged)" --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
      --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
      --seed-file="$dir/munge/munged.seed" --force ||
      die "munged did not start (see $dir/munge/munged.log)"
  fi
  if ! alive "$dir/slurmctld.pid"; then
    SLURM_CONF=$conf "$(bin slurmctld)" -f "$conf" ||
      die "slurmctld did not start (see $dir/log/slurmctld.log)"
  fi
  if ! alive "$dir/slurmd.pid"; then
    SLURM_CONF=$conf "$(bin slurmd)" -f "$conf" -N "$node" ||
      die "slurmd did not start (see $dir/log/slurmd.log)"
  fi
  for _ in $(seq 1 60); do
    if node_up; then
      echo "slurm-local: up ($node, $(nproc) CPUs, partition lantern; SLURM_CONF=$conf)"
      return 0
    fi
    sleep 0.5
  done
  die "the node did not come up in 30 s (see $dir/log/)"
}

down() {
  local pids=()
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    if alive "$f"; then
      pids+=("$(cat "$f")")
      kill "$(cat "$f")" 2>/dev/null || true
    fi
  done
  for _ in $(seq 1 60); do
    local left=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && left=1; done
    [ $left -eq 0 ] && break
    sleep 0.25
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  # Jobs' steps left by a killed slurmd (slurmstepd) belong to this cluster too.
  pkill -f "slurmstepd.*$dir" 2>/dev/null || true
  echo "slurm-local: down"
}

status() {
  if [ -f "$conf" ] && node_up; then
    echo "slurm-local: up (SLURM_CONF=$conf)"
    SLURM_CONF=$conf sinfo
    return 0
  fi
  echo "slurm-local: down"
  return 1
}

case ${1:-} in
  up) up ;;
  down) down ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *)
    echo "usage: tools/slurm-local.sh up|down|status|env" >&2
    exit 2
    ;;
esac
