# Shared by render-frames.sh and bench-sweep.sh (sourced, not run): finding gbr, the sbatch
# options both accept, waiting for jobs and naming the tasks that failed. docs/scale-out.md
# describes the scripts.
SLURM_SCRIPTS_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SLURM_REPO_DIR="$(cd "$SLURM_SCRIPTS_DIR/../.." && pwd)"

die() { echo "$SCRIPT_NAME: $*" >&2; exit 2; }

# The gbr binary the tasks run, as an absolute path (tasks start in other processes, on other
# nodes, where a relative path or PATH may differ): $GBR if set, else the repository's release
# build (README's first command makes it), else gbr on PATH.
find_gbr() {
    local gbr
    if [[ -n "${GBR:-}" ]]; then
        gbr="$GBR"
        [[ "$gbr" == */* ]] || gbr="$(command -v "$gbr" || true)"
        [[ -n "$gbr" && -x "$gbr" ]] || die "GBR=$GBR is not an executable file"
    elif [[ -x "$SLURM_REPO_DIR/build/release/gbr" ]]; then
        gbr="$SLURM_REPO_DIR/build/release/gbr"
    else
        gbr="$(command -v gbr || true)"
        [[ -n "$gbr" ]] || die "no gbr: set GBR, build $SLURM_REPO_DIR/build/release/gbr (README) or put gbr on PATH"
    fi
    realpath "$gbr"
}

absolute() { realpath -m -- "$1"; }

positive_integer() { [[ "$1" =~ ^[1-9][0-9]*$ ]]; }

# common_sbatch_option OPTION VALUE: the sbatch arguments of one of the options both scripts
# take for the cluster's resources (appended to SBATCH_ARGS), or false for another option.
common_sbatch_option() {
    case "$1" in
        -p|--partition) SBATCH_ARGS+=("--partition=$2") ;;
        -A|--account) SBATCH_ARGS+=("--account=$2") ;;
        -t|--time) SBATCH_ARGS+=("--time=$2") ;;
        # GRES is what every Slurm with GPUs configures; --gpus needs select/cons_tres.
        --gpus) positive_integer "$2" || die "--gpus wants a positive integer, not '$2'"
                SBATCH_GPU_ARGS+=("--gres=gpu:$2") ;;
        *) return 1 ;;
    esac
}

# parse_arguments "$@": the command line both scripts share. Sets WAIT (0/1), TASKS and LOGS
# ("" when not given), SBATCH_ARGS and SBATCH_GPU_ARGS (common_sbatch_option), POSITIONAL and
# AFTER_DASHES (everything after --). The script's own options with a value are the names in
# SCRIPT_VALUE_OPTIONS, handed to its script_option NAME VALUE.
parse_arguments() {
    WAIT=0 TASKS="" LOGS=""
    POSITIONAL=() AFTER_DASHES=() SBATCH_ARGS=() SBATCH_GPU_ARGS=()
    local value_options=" --tasks --logs -p --partition -A --account -t --time --gpus ${SCRIPT_VALUE_OPTIONS[*]} "
    while (($#)); do
        case "$1" in
            -h|--help) usage; exit 0 ;;
            --wait) WAIT=1 ;;
            --) shift; AFTER_DASHES=("$@"); break ;;
            -*)
                [[ "$value_options" == *" $1 "* ]] || die "unknown option $1 (see --help)"
                (($# >= 2)) || die "$1 needs a value"
                case "$1" in
                    --tasks) positive_integer "$2" || die "--tasks wants a positive integer, not '$2'"
                             TASKS="$2" ;;
                    --logs) LOGS="$2" ;;
                    *) common_sbatch_option "$1" "$2" || script_option "$1" "$2" ;;
                esac
                shift ;;
            *) POSITIONAL+=("$1") ;;
        esac
        shift
    done
}

COMMON_OPTIONS_HELP='  -p, --partition P   the partition (queue) to submit to
  -A, --account A     the account to charge
  -t, --time T        the time limit of each task (sbatch --time syntax: MIN, H:MM:SS, D-H)
  --gpus N            N GPUs per task (--gres=gpu:N): gbr then renders on the vendor'"'"'s EGL'

# submit ARGS...: sbatch --parsable ARGS; prints the job id (without a cluster name).
submit() {
    local out
    out="$(sbatch --parsable "$@")" || { echo "$SCRIPT_NAME: sbatch refused the job" >&2; exit 1; }
    echo "${out%%;*}"
}

# wait_for_jobs ID...: returns when squeue lists none of the jobs (every task has ended). It
# polls at 5 % of the time waited so far, between 0.2 s and 10 s: a short run returns promptly
# and a long one costs the controller one query every 10 s. A failed query (a busy controller)
# is retried; a job the controller no longer knows has ended.
wait_for_jobs() {
    local ids="$1" start="${EPOCHREALTIME/./}" listed err
    shift
    for id in "$@"; do ids+=",$id"; done
    while true; do
        if listed="$(squeue -h -j "$ids" -o %i 2>&1)"; then
            [[ -z "$listed" ]] && return 0
        else
            err="$listed"
            [[ "$err" == *"Invalid job id"* ]] && return 0
        fi
        local waited_us=$(( ${EPOCHREALTIME/./} - start ))
        local pause_ms=$(( waited_us / 20000 ))
        (( pause_ms < 200 )) && pause_ms=200
        (( pause_ms > 10000 )) && pause_ms=10000
        sleep "$((pause_ms / 1000)).$(printf '%03d' $((pause_ms % 1000)))"
    done
}

# failed_tasks JOB_ID LOG_PATTERN: for each task of JOB_ID (an array or a single job) that did
# not complete, one line naming it, its state and exit code and its log (LOG_PATTERN with %a
# the task id), then the log's last lines. True when every task completed. Reads the
# controller's records (no accounting database needed), which it keeps MinJobAge seconds
# (300 by default) after a job ends.
failed_tasks() {
    local job="$1" pattern="$2" line failed=0 records
    records="$(scontrol -o show job "$job" 2>&1)" || {
        echo "$SCRIPT_NAME: no record of job $job left to check: $records" >&2; return 1; }
    while read -r line; do
        [[ -n "$line" ]] || continue
        local state task exit_code log
        state="$(field JobState "$line")"
        [[ "$state" == COMPLETED ]] && continue
        task="$(field ArrayTaskId "$line")"
        exit_code="$(field ExitCode "$line")"
        log="${pattern//%a/${task:-0}}"
        local what="job $job"
        [[ -n "$task" ]] && what="task $task of job $job"
        if [[ -f "$log" ]]; then
            echo "$SCRIPT_NAME: $what ended $state (exit $exit_code): log $log" >&2
            tail -5 "$log" | sed 's/^/  | /' >&2
        else
            echo "$SCRIPT_NAME: $what ended $state (reason $(field Reason "$line")) without starting: no log $log" >&2
        fi
        failed=1
    done <<<"$records"
    return "$failed"
}

# field NAME RECORD: the value of NAME=value in a one-line scontrol record.
field() {
    local rest=" $2"
    [[ "$rest" == *" $1="* ]] || return 0
    rest="${rest#* "$1"=}"
    echo "${rest%% *}"
}

