#!/usr/bin/env bash
# One task of render-frames.sh's job array (sbatch copies this script at submission; it needs
# nothing else of the repository). Arguments: GBR SCENE FIRST LAST STEP TASKS OUT_PATTERN
# [GBR_RENDER_OPTIONS...]. Task k renders frames FIRST + (k + j TASKS) STEP up to LAST, in one
# gbr process (the scene is uploaded once per task), skipping frames that already exist: a
# requeued task resumes where it was stopped.
set -euo pipefail

# frame_path PATTERN FRAME: PATTERN with its run of # replaced by FRAME, zero-padded to the
# run's length, as gbr names the frames (render-frames.sh sources this file for it).
frame_path() {
    local pattern="$1" hashes before
    [[ "$pattern" =~ \#+ ]] || { echo "$pattern"; return; }
    hashes="${BASH_REMATCH[0]}"
    before="${pattern%%"$hashes"*}"
    printf '%s%0*d%s\n' "$before" "${#hashes}" "$2" "${pattern#"$before$hashes"}"
}
[[ "${BASH_SOURCE[0]}" == "$0" ]] || return 0

GBR="$1" SCENE="$2" FIRST="$3" LAST="$4" STEP="$5" TASKS="$6" OUT_PATTERN="$7"
shift 7
TASK="${SLURM_ARRAY_TASK_ID:-0}"
START=$((FIRST + TASK * STEP))
STRIDE=$((TASKS * STEP))
echo "render-task: task $TASK of $TASKS (job ${SLURM_JOB_ID:-?}), restart ${SLURM_RESTART_COUNT:-0}, on $(hostname), $(date -u +%FT%T.%3NZ): frames $START:$LAST:$STRIDE"

# On a CPU node llvmpipe may start a thread per core of the whole machine; a task that asked
# for --cpus-per-task gets that many, unless LP_NUM_THREADS says otherwise.
if [[ -z "${LP_NUM_THREADS:-}" && -n "${SLURM_CPUS_PER_TASK:-}" ]]; then
    export LP_NUM_THREADS="$SLURM_CPUS_PER_TASK"
fi

# Slurm stops a task (scancel, requeue, time limit) with SIGTERM to each of its processes,
# which ends gbr before it can remove the temporary file of the frame it was writing (its
# finished frames are complete: each is renamed into place only when written). The
# temporaries are hidden names beside the frame, .NAME.tmp-PID-...: remove those of this
# task's frames and this gbr alone (other tasks write into the same folder).
gbr_pid=""
remove_temporaries() {
    [[ -n "$gbr_pid" ]] || return 0
    local frame path
    for ((frame = START; frame <= LAST; frame += STRIDE)); do
        path="$(frame_path "$OUT_PATTERN" "$frame")"
        rm -f -- "$(dirname "$path")/.$(basename "$path").tmp-$gbr_pid-"*
    done
}
stop() {
    if [[ -n "$gbr_pid" ]]; then
        kill -TERM "$gbr_pid" 2>/dev/null || true  # Slurm's SIGTERM may have ended it already
        wait "$gbr_pid" 2>/dev/null || true
    fi
    remove_temporaries
    echo "render-task: task $TASK stopped by a signal, $(date -u +%FT%T.%3NZ)"
    exit 143
}
trap stop TERM INT

# In the background with a wait, so that the trap runs as soon as the signal arrives.
"$GBR" render "$SCENE" --frames "$START:$LAST:$STRIDE" -o "$OUT_PATTERN" "$@" &
gbr_pid=$!
status=0
wait "$gbr_pid" || status=$?
echo "render-task: task $TASK ended with exit status $status, $(date -u +%FT%T.%3NZ)"
exit "$status"
