#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, from Debian's packages (slurmctld, slurmd,
# slurm-client, munge), everything in one folder: its own munge key and socket, configuration,
# state, spool and logs, and ports of its own, so it touches nothing of a real cluster.
#   local-cluster.sh start DIR   writes DIR/slurm.conf, starts munged, slurmctld and slurmd,
#                                waits until the node takes jobs; then: export SLURM_CONF=DIR/slurm.conf
#   local-cluster.sh stop DIR    stops them
# tests/slurm/sharded_build.sh runs a sharded build through it.
set -euo pipefail
action=${1:?usage: local-cluster.sh start|stop DIR}
dir=$(mkdir -p "${2:?usage: local-cluster.sh start|stop DIR}" && cd "$2" && pwd)
conf="$dir/slurm.conf"

stop() {
  if [[ -f "$conf" ]]; then SLURM_CONF="$conf" scontrol shutdown >/dev/null 2>&1 || true; fi
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    # The daemon removes its own pid file as it shuts down, so the file can go between a test
    # and the read: a file that is gone is a daemon that has stopped.
    pid=$(cat "$pidfile" 2>/dev/null) || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
  [[ -S "$dir/munge/munge.socket" ]] && munged --stop --socket="$dir/munge/munge.socket" >/dev/null 2>&1 || true
  return 0
}

# A port nothing listens on, from a range of its own.
free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 20000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then echo "$port"; return; fi
  done
  echo "local-cluster: no free port found" >&2
  return 1
}

case "$action" in
  stop) stop ;;
  start)
    for tool in munged slurmctld slurmd sbatch scontrol sinfo; do
      command -v "$tool" >/dev/null || { echo "local-cluster: $tool is missing (scripts/install-test-tools.sh installs it)" >&2; exit 1; }
    done
    stop
    mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
    # munged wants its key private and the socket's folder traversable by the clients.
    chmod 711 "$dir/munge"
    if [[ ! -f "$dir/munge/munge.key" ]]; then
      dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
      chmod 400 "$dir/munge/munge.key"
    fi
    munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
           --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"
    node=$(hostname -s)
    user=$(id -un)
    cat > "$conf" <<CONF
# Written by scripts/slurm/local-cluster.sh: one node, this machine, for tests.
ClusterName=s2d-local
SlurmctldHost=$node
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# No cgroups (containers, CI): processes tracked by their parents, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=s2d Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF="$conf"
    slurmctld -f "$conf" -i
    slurmd -f "$conf"
    for _ in $(seq 100); do
      state=$(sinfo -h -n "$node" -o '%T' 2>/dev/null || true)
      [[ "$state" == idle* ]] && { echo "local-cluster: $node idle; export SLURM_CONF=$conf"; exit 0; }
      sleep 0.2
    done
    echo "local-cluster: the node did not come up (state '${state:-none}'); logs in $dir/log" >&2
    tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
    stop
    exit 1
    ;;
  *) echo "local-cluster: unknown action '$action' (start, stop)" >&2; exit 2 ;;
esac
