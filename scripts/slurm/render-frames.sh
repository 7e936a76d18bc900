#!/usr/bin/env bash
# Renders a frame range of an animated scene as one Slurm job array (SPEC 13,
# docs/scale-out.md). Run with --help for the usage.
set -euo pipefail
SCRIPT_NAME="render-frames"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
source "$SLURM_SCRIPTS_DIR/render-task.sh"  # frame_path

usage() {
    cat <<EOF
usage: render-frames.sh [OPTIONS] SCENE A:B[:STEP] OUT_PATTERN [-- SBATCH_OPTIONS...]

Renders frames A..B (inclusive, every STEP-th) of SCENE's animation with 'gbr render
--frames' as one Slurm job array of N tasks. Task k (0-based) renders every N-th frame from
the k-th on (interleaved: tasks finish together even when the cost of frames changes along
the sequence). OUT_PATTERN names the frames as gbr does (out.####.exr: #### is the
zero-padded frame number). Tasks are requeued when their node fails; a requeued task skips
the frames it already wrote. Prints the array's job id as its first line.

Options:
  --tasks N           array tasks (default: one per 10 frames; at most one per frame)
  --wait              return when every task has ended; exit 0 only if every frame exists,
                      else 1 naming each failed task's log and the missing frames
  --render-args ARGS  more 'gbr render' options, split at spaces (e.g. '--size 1920x1080
                      --fps 30'); --frames and -o are the script's
  --logs DIR          the tasks' logs, render-JOBID_TASK.log (default: OUT_PATTERN's folder/logs)
$COMMON_OPTIONS_HELP
  -h, --help          this text

Options after -- go to sbatch unchanged (e.g. --qos=high --exclusive --mem=8G).
The gbr binary: \$GBR if set, else $SLURM_REPO_DIR/build/release/gbr, else gbr on PATH.
SCENE, OUT_PATTERN, the logs and gbr must be on a file system every node sees.
EOF
}

RENDER_ARGS=()
SCRIPT_VALUE_OPTIONS=(--render-args)
script_option() { local more; read -r -a more <<<"$2"; RENDER_ARGS+=("${more[@]}"); }
parse_arguments "$@"
SBATCH_ARGS+=("${AFTER_DASHES[@]}")
((${#POSITIONAL[@]} == 3)) || die "wants SCENE A:B[:STEP] OUT_PATTERN (see --help)"
SCENE="${POSITIONAL[0]}"
RANGE="${POSITIONAL[1]}"
OUT_PATTERN="$(absolute "${POSITIONAL[2]}")"

[[ -f "$SCENE" ]] || die "$SCENE: no such scene file"
SCENE="$(absolute "$SCENE")"
[[ "$RANGE" =~ ^([0-9]+):([0-9]+)(:([1-9][0-9]*))?$ ]] ||
    die "frame range '$RANGE': wants A:B or A:B:STEP (non-negative integers, STEP >= 1)"
FIRST=$((10#${BASH_REMATCH[1]}))
LAST=$((10#${BASH_REMATCH[2]}))
STEP=$((10#${BASH_REMATCH[4]:-1}))
((FIRST <= LAST)) || die "frame range '$RANGE': A is after B"
[[ "$(basename "$OUT_PATTERN")" =~ ^[^#]*#+[^#]*$ && "$(dirname "$OUT_PATTERN")" != *"#"* ]] ||
    die "$OUT_PATTERN: the file name needs one run of # for the frame number (out.####.exr)"
COUNT=$(((LAST - FIRST) / STEP + 1))
TASKS="${TASKS:-$(((COUNT + 9) / 10))}"
((TASKS <= COUNT)) || TASKS=$COUNT
GBR_BIN="$(find_gbr)"
OUT_DIR="$(dirname "$OUT_PATTERN")"
LOGS="$(absolute "${LOGS:-$OUT_DIR/logs}")"
mkdir -p "$OUT_DIR" "$LOGS"
LOG_PATTERN="$LOGS/render-%A_%a.log"

# --open-mode=append: a requeued task adds to its log instead of truncating it.
JOB="$(submit --job-name=gbr-render --array="0-$((TASKS - 1))" --requeue --open-mode=append \
    --output="$LOG_PATTERN" "${SBATCH_GPU_ARGS[@]}" "${SBATCH_ARGS[@]}" \
    "$SLURM_SCRIPTS_DIR/render-task.sh" "$GBR_BIN" "$SCENE" "$FIRST" "$LAST" "$STEP" "$TASKS" \
    "$OUT_PATTERN" "${RENDER_ARGS[@]}")"
echo "$JOB"
echo "$SCRIPT_NAME: job $JOB: frames $FIRST..$LAST step $STEP ($COUNT) in $TASKS tasks, logs ${LOG_PATTERN//%A/$JOB}" >&2
((WAIT)) || exit 0

wait_for_jobs "$JOB"
status=0
failed_tasks "$JOB" "${LOG_PATTERN//%A/$JOB}" || status=1
missing=()
for ((frame = FIRST; frame <= LAST; frame += STEP)); do
    path="$(frame_path "$OUT_PATTERN" "$frame")"
    [[ -f "$path" ]] || missing+=("$path")
done
if ((${#missing[@]})); then
    echo "$SCRIPT_NAME: ${#missing[@]} of $COUNT frames missing: ${missing[*]:0:5}$( ((${#missing[@]} > 5)) && echo ' ...')" >&2
    status=1
fi
((status)) || echo "$SCRIPT_NAME: job $JOB: all $COUNT frames written" >&2
exit "$status"
