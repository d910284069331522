#!/usr/bin/env bash
# A real single-node Slurm for one test, in a folder of its own: its own munged (key,
# socket), slurmctld and slurmd on this host, no cgroups, no accounting.
#
#   tests/tools/slurm_local.sh start DIR   # then: export SLURM_CONF=DIR/slurm.conf
#   tests/tools/slurm_local.sh stop DIR
#
# Needs root (slurmd runs jobs as their user) and Debian's slurm-wlm and munge. Ports
# come from this shell's pid, so two folders do not collide.
set -euo pipefail
cmd="$1" dir="$(mkdir -p "$2" && cd "$2" && pwd)"
stop() {
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  [ -S "$dir/munge/munge.socket" ] && munged --stop --socket="$dir/munge/munge.socket" 2>/dev/null || true
}
if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$cmd" = start ] || { echo "usage: slurm_local.sh start|stop DIR" >&2; exit 2; }

mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
chmod 0700 "$dir/munge"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$dir/munge/munge.key"
munged -f --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" --log-file="$dir/log/munged.log" \
  --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed"

host="$(hostname -s)"
port=$((20000 + ($$ % 10000) * 2))
cat > "$dir/slurm.conf" <<CONF
ClusterName=shardkit
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld
slurmd
# Ready once the node is idle.
for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then exit 0; fi
  sleep 0.5
done
echo "slurm_local.sh: the node did not come up; logs in $dir/log" >&2
stop
exit 1
