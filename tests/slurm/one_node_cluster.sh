# A one-node Slurm cluster (Debian 12's slurm-wlm with munge) that lives entirely in a private
# folder: configuration, state, spool, logs, PID files and the munge key and socket. Nothing
# under /etc, /var or /run is read or changed and no system service is involved, so a CI
# machine is left as it was. docs/scale-out.md describes it and why each setting.
#
# Sourced by tests/slurm/test_slurm_scripts.sh:
#   slurm_cluster_unavailable   prints why a cluster cannot start here (true) or nothing (false)
#   slurm_cluster_start DIR     starts munged, slurmctld and slurmd under DIR (exports SLURM_CONF)
#                               and returns once the node is idle; false with the logs' tails.
#                               DIR's parents must be searchable by all (munged checks).
#   slurm_cluster_stop          cancels every job, waits for them, stops each daemon it started
#                               by its PID; safe to call twice (put it in an EXIT trap)
#   slurm_cluster_processes     prints the processes of the cluster still running (its daemons
#                               and jobs: after slurm_cluster_stop, none is right)
# SLURM_CLUSTER_JOBS_PER_CORE=N: jobs that may share one core (default 4; 1: one job a core).
# Run directly for a cluster to try the scripts by hand, stopped when the shell exits:
#   bash tests/slurm/one_node_cluster.sh shell
SLURM_CLUSTER_DIR=""
SLURM_CLUSTER_STOPPED_DIR=""
SLURM_CLUSTER_NODE="gbr-node"
declare -A SLURM_CLUSTER_PIDS=()

slurm_cluster_unavailable() {
    if [[ "$(id -u)" != 0 ]]; then
        echo "slurmd runs jobs as their owner and must run as root (this is uid $(id -u))"
        return 0
    fi
    local tool missing=()
    for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
        command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
    done
    if ((${#missing[@]})); then
        echo "missing ${missing[*]} (scripts/install-deps.sh installs slurm-wlm and munge)"
        return 0
    fi
    return 1
}

# Two TCP ports free now, for slurmctld and slurmd: another cluster on this machine (another
# checkout's test running at the same time) must not share them.
slurm_cluster_free_ports() {
    python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in socks))'
}

slurm_cluster_write_conf() {
    local dir="$1" ctld_port="$2" slurmd_port="$3" node_hw oversubscribe=NO
    local per_core="${SLURM_CLUSTER_JOBS_PER_CORE:-4}"
    ((per_core > 1)) && oversubscribe="FORCE:$per_core"
    # The node's real CPUs and memory (slurmd drains a node configured with more than it has).
    node_hw="$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]* //')"
    cat >"$dir/slurm.conf" <<EOF
ClusterName=gbrtest
# The controller's name must be this host's; its address is pinned in case the name does not
# resolve.
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
LogTimeFormat=iso8601_ms
# No cgroups: process tracking by parent PID, no task binding, no accounting database.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# Array tasks share the node, by cores; the scheduler starts a submitted job at once.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
# A cancelled or requeued task gets SIGTERM, then SIGKILL after KillWait seconds.
KillWait=5
ReturnToService=2
InactiveLimit=0
MinJobAge=300
NodeName=$SLURM_CLUSTER_NODE NodeAddr=127.0.0.1 $node_hw State=UNKNOWN
# Up to SLURM_CLUSTER_JOBS_PER_CORE jobs on one core (default 4): a test's 4 or 8 tasks then
# run at once on a 2-core machine instead of in waves, each wave costing a scheduling pass.
PartitionName=test Nodes=$SLURM_CLUSTER_NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=$oversubscribe
EOF
}

# slurm_cluster_wait SECONDS COMMAND...: polls COMMAND every 0.1 s until it succeeds.
slurm_cluster_wait() {
    local deadline=$((SECONDS + $1)); shift
    until "$@" >/dev/null 2>&1; do
        ((SECONDS < deadline)) || return 1
        sleep 0.1
    done
}

slurm_cluster_alive() { kill -0 "${SLURM_CLUSTER_PIDS[$1]}" 2>/dev/null; }
slurm_cluster_node_idle() { [[ "$(sinfo -h -n "$SLURM_CLUSTER_NODE" -o %t)" == idle ]]; }

slurm_cluster_logs() {
    local log
    for log in "$SLURM_CLUSTER_DIR"/log/*.log; do
        [[ -e "$log" ]] || continue
        echo "--- $log (last lines)"
        tail -15 "$log" | sed 's/^/  | /'
    done
}

# slurm_cluster_daemon NAME COMMAND...: starts a daemon in the foreground of a background job
# and records its PID. The test's own LD_PRELOAD (the sanitized suite preloads Mesa's driver)
# is not the daemons' business; jobs still get it, through sbatch's environment.
slurm_cluster_daemon() {
    local name="$1"; shift
    env -u LD_PRELOAD "$@" >>"$SLURM_CLUSTER_DIR/log/$name.out" 2>&1 &
    SLURM_CLUSTER_PIDS[$name]=$!
}

slurm_cluster_start() {
    local dir="$1" ports
    SLURM_CLUSTER_DIR="$dir"
    mkdir -p "$dir"/{munge,state,spool,run,log}
    # munged refuses a socket in a folder that not everyone may enter, at any level (mktemp -d
    # makes 0700): DIR's parents are the caller's to open, DIR is ours.
    chmod 755 "$dir" "$dir/munge"
    local up="$dir"
    while up="$(dirname "$up")" && [[ "$up" != / ]]; do
        if [[ ! "$(stat -c %A "$up")" =~ [xt]$ ]]; then
            echo "one_node_cluster: munged needs execute permission for all on $up (chmod o+x)"
            return 1
        fi
    done
    read -r -a ports <<<"$(slurm_cluster_free_ports)"
    slurm_cluster_write_conf "$dir" "${ports[0]}" "${ports[1]}"
    export SLURM_CONF="$dir/slurm.conf"

    mungekey -c -k "$dir/munge/munge.key"
    slurm_cluster_daemon munged munged -F --socket="$dir/munge/munge.sock" \
        --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
        --seed-file="$dir/munge/munge.seed" --log-file="$dir/log/munged.log"
    if ! slurm_cluster_wait 10 test -S "$dir/munge/munge.sock"; then
        echo "one_node_cluster: munged did not open its socket"; slurm_cluster_logs; return 1
    fi
    slurm_cluster_daemon slurmctld slurmctld -D
    slurm_cluster_daemon slurmd slurmd -D -N "$SLURM_CLUSTER_NODE"
    if ! slurm_cluster_wait 20 slurm_cluster_node_idle; then
        local name
        for name in munged slurmctld slurmd; do
            slurm_cluster_alive "$name" || echo "one_node_cluster: $name exited"
        done
        echo "one_node_cluster: the node did not become idle in 20 s"; slurm_cluster_logs
        return 1
    fi
}

slurm_cluster_processes() {
    local dir="${SLURM_CLUSTER_DIR:-$SLURM_CLUSTER_STOPPED_DIR}"
    [[ -n "$dir" ]] || return 0
    # Every daemon, slurmstepd and job process of this cluster has its SLURM_CONF in its
    # environment (the daemons got it from here, the jobs from sbatch); the scan itself must not.
    env -u SLURM_CONF python3 - "$dir/slurm.conf" <<'PY'
import os, sys
want = b"SLURM_CONF=" + sys.argv[1].encode()
for pid in filter(str.isdigit, os.listdir("/proc")):
    try:
        if want in open(f"/proc/{pid}/environ", "rb").read().split(b"\0"):
            print(pid, open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode())
    except OSError:
        pass
PY
}

# slurm_cluster_stop_pid NAME: SIGTERM, up to 10 s to exit, then SIGKILL.
slurm_cluster_stop_pid() {
    local name="$1" pid="${SLURM_CLUSTER_PIDS[$1]}"
    kill -TERM "$pid" 2>/dev/null || return 0
    local deadline=$((SECONDS + 10))
    while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.05; done
    if kill -0 "$pid" 2>/dev/null; then
        echo "one_node_cluster: $name (PID $pid) ignored SIGTERM for 10 s: SIGKILL"
        kill -KILL "$pid" 2>/dev/null
    fi
    wait "$pid" 2>/dev/null || true
}

slurm_cluster_stop() {
    [[ -n "$SLURM_CLUSTER_DIR" ]] || return 0
    # slurmd does not kill running jobs when it stops: cancel them first, while it runs.
    if slurm_cluster_alive slurmctld 2>/dev/null; then
        local jobs
        jobs="$(squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ')"
        if [[ -n "${jobs// /}" ]]; then
            # shellcheck disable=SC2086  # one argument per job id
            scancel $jobs 2>/dev/null || true
            slurm_cluster_wait 30 test -z "$(squeue -h -o %A 2>/dev/null)" ||
                echo "one_node_cluster: jobs still listed 30 s after scancel: $jobs"
        fi
    fi
    local name
    for name in slurmd slurmctld munged; do
        [[ -n "${SLURM_CLUSTER_PIDS[$name]:-}" ]] && slurm_cluster_stop_pid "$name"
        unset "SLURM_CLUSTER_PIDS[$name]"
    done
    SLURM_CLUSTER_STOPPED_DIR="$SLURM_CLUSTER_DIR"
    SLURM_CLUSTER_DIR=""
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
    set -euo pipefail
    [[ "${1:-}" == shell ]] || { echo "usage: bash $0 shell" >&2; exit 2; }
    if why="$(slurm_cluster_unavailable)"; then echo "one_node_cluster: $why" >&2; exit 1; fi
    dir="$(mktemp -d)"
    trap 'slurm_cluster_stop; rm -rf "$dir"' EXIT
    slurm_cluster_start "$dir"
    echo "one-node cluster up: SLURM_CONF=$SLURM_CONF (exit the shell to stop it)"
    bash -i || true
fi
