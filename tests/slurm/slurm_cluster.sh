# A single-node Slurm cluster in a temporary folder, for tests/slurm/test_slurm_sweep.sh (sourced).
# Debian's slurm-wlm and munge, installed if missing; munged, slurmctld and slurmd run as root
# with their key, sockets, state, logs and configuration under $SLURM_DIR, on their own ports, so
# they touch no system Slurm. slurm_cluster_stop ends exactly the daemons slurm_cluster_start began.

# Exit 77 (skipped) with the reason.
slurm_skip() { echo "SKIP: $*" >&2; exit 77; }

slurm_install() {
  command -v sbatch >/dev/null && command -v slurmctld >/dev/null && command -v munged >/dev/null && return 0
  [ "$(id -u)" = 0 ] || slurm_skip "Slurm is not installed and installing it needs root (apt-get install slurm-wlm munge)"
  command -v apt-get >/dev/null || slurm_skip "Slurm is not installed and there is no apt-get"
  echo "installing slurm-wlm and munge (apt-get)" >&2
  if ! DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge >&2; then
    apt-get update >&2 || true
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge >&2 ||
      slurm_skip "apt-get install slurm-wlm munge failed"
  fi
}

# A free TCP port from $1 on (the daemons' ports).
slurm_free_port() {
  local p=$1
  while (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; do p=$((p + 1)); done
  echo "$p"
}

slurm_cluster_start() {
  local cpus=$1
  [ "$(id -u)" = 0 ] || slurm_skip "the test cluster's daemons run as root (SlurmUser=root)"
  SLURM_DIR=$(mktemp -d /tmp/thicken-slurm.XXXXXX)
  chmod 700 "$SLURM_DIR"
  mkdir -p "$SLURM_DIR/state" "$SLURM_DIR/spool" "$SLURM_DIR/munge"
  local host
  host=$(hostname -s)
  local ctld_port slurmd_port
  ctld_port=$(slurm_free_port 16817)
  slurmd_port=$(slurm_free_port $((ctld_port + 1)))
  mungekey --create --keyfile="$SLURM_DIR/munge/munge.key" >/dev/null 2>&1 ||
    dd if=/dev/urandom of="$SLURM_DIR/munge/munge.key" bs=1 count=1024 2>/dev/null
  chmod 600 "$SLURM_DIR/munge/munge.key"
  munged --force --key-file="$SLURM_DIR/munge/munge.key" --socket="$SLURM_DIR/munge/munge.socket" \
    --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/munge/munged.log" \
    --seed-file="$SLURM_DIR/munge/munged.seed" || slurm_skip "munged does not start: $(tail -3 "$SLURM_DIR/munge/munged.log")"
  cat >"$SLURM_DIR/slurm.conf" <<CONF
ClusterName=thickentest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/slurmctld.log
SlurmdLogFile=$SLURM_DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
KillWait=10
MinJobAge=600
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$SLURM_DIR/slurm.conf
  slurmctld -f "$SLURM_CONF" || slurm_skip "slurmctld does not start: $(tail -3 "$SLURM_DIR/slurmctld.log")"
  slurmd -f "$SLURM_CONF" || slurm_skip "slurmd does not start: $(tail -3 "$SLURM_DIR/slurmd.log")"
  local i
  for i in $(seq 60); do
    if sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then return 0; fi
    sleep 1
  done
  echo "slurmctld log:" >&2; tail -20 "$SLURM_DIR/slurmctld.log" >&2
  echo "slurmd log:" >&2; tail -20 "$SLURM_DIR/slurmd.log" >&2
  slurm_skip "the test node did not come up within 60 s"
}

# Ends the daemons this cluster started (by their pid files), slurmd first.
slurm_cluster_stop() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  local f pid
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    pid=$(cat "$SLURM_DIR/$f" 2>/dev/null) || continue
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  [ -n "${KEEP_SLURM_DIR:-}" ] || rm -rf "$SLURM_DIR"
}
