# Sourced by the cluster tests: a single-node Slurm (munge, slurmctld, slurmd) in a scratch
# directory, on ports of its own, stopped by slurm_cluster_stop (the tests trap it on EXIT).
# Needs root (slurmd runs jobs as the submitting user) and Debian's munge, slurmctld, slurmd
# and slurm-client (scripts/setup.sh installs them).

slurm_cluster_start() {  # DIR
    SLURM_DIR=$1
    mkdir -p "$SLURM_DIR"/{state,spool,log,munge}
    chmod 700 "$SLURM_DIR/munge"
    dd if=/dev/urandom of="$SLURM_DIR/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$SLURM_DIR/munge/munge.key"
    munged --force --key-file="$SLURM_DIR/munge/munge.key" --socket="$SLURM_DIR/munge/munge.socket" \
        --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/log/munged.log" \
        --seed-file="$SLURM_DIR/munge/munge.seed" || return 1
    local host cpus port
    host=$(hostname -s)
    cpus=$(nproc)
    port=$((20000 + RANDOM % 20000))
    cat > "$SLURM_DIR/slurm.conf" <<CONF
ClusterName=rmdftest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.socket
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=10
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF=$SLURM_DIR/slurm.conf
    slurmctld -f "$SLURM_CONF" || return 1
    slurmd -f "$SLURM_CONF" || return 1
    local i
    for i in $(seq 1 60); do
        if sinfo -h -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then return 0; fi
        sleep 1
    done
    echo "slurm did not come up; logs in $SLURM_DIR/log" >&2
    tail -n 20 "$SLURM_DIR"/log/*.log >&2
    return 1
}

slurm_cluster_stop() {
    [ -n "${SLURM_DIR:-}" ] || return 0
    local f
    for f in slurmd slurmctld munge/munged; do
        if [ -f "$SLURM_DIR/$f.pid" ]; then kill "$(cat "$SLURM_DIR/$f.pid")" 2>/dev/null || true; fi
    done
    sleep 1
    for f in slurmd slurmctld munge/munged; do
        if [ -f "$SLURM_DIR/$f.pid" ]; then kill -9 "$(cat "$SLURM_DIR/$f.pid")" 2>/dev/null || true; fi
    done
}
