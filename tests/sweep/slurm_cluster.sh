# Sourced: slurm_cluster_start DIR starts a one-node Slurm cluster of this machine for the
# current user: munged, slurmctld and slurmd on loopback ports, with a munge key, slurm.conf and
# state under DIR (Debian's slurm-wlm and munge, scripts/lib/common.sh installs them). It
# exports SLURM_CONF, so sbatch, squeue and scontrol talk to it, and stops the daemons it started
# (by their process ids) on exit. The node has the machine's CPUs.
slurm_cluster_pids=()
slurm_cluster_stop() {
  [ -n "${SLURM_CONF:-}" ] && scancel --user="$(id -un)" >/dev/null 2>&1
  local p
  for p in "${slurm_cluster_pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${slurm_cluster_pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  slurm_cluster_pids=()
  [ -n "${slurm_cluster_sock:-}" ] && rm -rf "$slurm_cluster_sock"
  slurm_cluster_sock=""
}
slurm_cluster_start() {
  local d="$1" t
  for t in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$t" >/dev/null || PATH="$PATH:/usr/sbin"
    command -v "$t" >/dev/null || { echo "FAIL: $t not found: install slurm-wlm and munge (scripts/lib/common.sh)"; return 1; }
  done
  # munged wants its key private and every folder above its socket open to all (execute): the
  # socket has its own folder in /tmp, whatever DIR's parents allow.
  rm -rf "$d"; mkdir -p "$d/state" "$d/spool" "$d/munge"; chmod 700 "$d/munge"
  slurm_cluster_sock="$(mktemp -d /tmp/arborist-munge.XXXXXX)"; chmod 755 "$slurm_cluster_sock"
  local user ports ctl_port node_port host cpus
  user="$(id -un)"; host="$(hostname -s)"; cpus="$(nproc)"
  ports="$(python3 -c 'import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in ss))')"
  read -r ctl_port node_port <<<"$ports"
  head -c 1024 /dev/urandom >"$d/munge/munge.key"; chmod 400 "$d/munge/munge.key"
  munged -F --key-file="$d/munge/munge.key" --socket="$slurm_cluster_sock/munge.socket" --pid-file="$d/munge/munged.pid" \
    --log-file="$d/munge/munged.log" --seed-file="$d/munge/munged.seed" >"$d/munge/stdout" 2>&1 &
  slurm_cluster_pids+=($!)
  cat >"$d/slurm.conf" <<CONF
ClusterName=arborist-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$slurm_cluster_sock/munge.socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$d/slurm.conf"
  for _ in $(seq 50); do [ -S "$slurm_cluster_sock/munge.socket" ] && break; sleep 0.1; done
  [ -S "$slurm_cluster_sock/munge.socket" ] || { echo "FAIL: munged did not start: $(cat "$d/munge/stdout" "$d/munge/munged.log")"; return 1; }
  slurmctld -D -i -f "$SLURM_CONF" >"$d/slurmctld.stdout" 2>&1 &
  slurm_cluster_pids+=($!)
  slurmd -D -N "$host" -f "$SLURM_CONF" >"$d/slurmd.stdout" 2>&1 &
  slurm_cluster_pids+=($!)
  local state=""
  for _ in $(seq 150); do
    state="$(sinfo -h -N -o %T 2>/dev/null)"
    [ "$state" = idle ] && return 0
    sleep 0.2
  done
  echo "FAIL: the Slurm node is not idle after 30 s (sinfo: '$state')"
  tail -n 5 "$d/slurmctld.log" "$d/slurmd.log" "$d/slurmctld.stdout" "$d/slurmd.stdout" 2>/dev/null
  return 1
}
