#!/usr/bin/env bash
# Runs a 'gbr bench --sweep' as a Slurm job array of shards and a merge job that depends on
# it (SPEC 13, docs/scale-out.md). Run with --help for the usage.
set -euo pipefail
SCRIPT_NAME="bench-sweep"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

usage() {
    cat <<EOF
usage: bench-sweep.sh [OPTIONS] SCENE OUTDIR [-- GBR_BENCH_OPTIONS...]

Runs the rows of 'gbr bench SCENE --sweep GBR_BENCH_OPTIONS' as one Slurm job array of N
shards ('gbr bench --shard K/N', K = 1..N, each into OUTDIR/shards/K), then a merge job that
starts when every shard has succeeded (--dependency=afterok; cancelled if one fails) and
leaves OUTDIR/bench.json, bench.csv and the plots. Shards are requeued when their node fails.
Prints the array's job id, then the merge job's id, one a line.

Options:
  --tasks N           shards (default 8)
  --wait              return when the merge job has ended; exit 0 only if it wrote
                      OUTDIR/bench.json, else 1 naming each failed job's log
  --logs DIR          the jobs' logs, shard-JOBID_TASK.log and merge-JOBID.log (default: OUTDIR/logs)
$COMMON_OPTIONS_HELP
                      (the shards only: the merge needs no GPU)
  --sbatch OPTION     one more sbatch option for the shards (repeatable, e.g. --sbatch --exclusive:
                      shards that share a node time each other's contention)
  -h, --help          this text

The gbr binary: \$GBR if set, else $SLURM_REPO_DIR/build/release/gbr, else gbr on PATH.
SCENE, OUTDIR, the logs and gbr must be on a file system every node sees.
EOF
}

SHARD_ARGS=()
SCRIPT_VALUE_OPTIONS=(--sbatch)
script_option() { SHARD_ARGS+=("$2"); }
parse_arguments "$@"
TASKS="${TASKS:-8}"
BENCH_ARGS=("${AFTER_DASHES[@]}")
((${#POSITIONAL[@]} == 2)) || die "wants SCENE OUTDIR (see --help)"
SCENE="${POSITIONAL[0]}"
[[ -f "$SCENE" ]] || die "$SCENE: no such scene file"
SCENE="$(absolute "$SCENE")"
OUTDIR="$(absolute "${POSITIONAL[1]}")"
GBR_BIN="$(find_gbr)"
LOGS="$(absolute "${LOGS:-$OUTDIR/logs}")"
mkdir -p "$OUTDIR/shards" "$LOGS"

ARRAY="$(submit --job-name=gbr-bench-shard --array="0-$((TASKS - 1))" --requeue \
    --open-mode=append --output="$LOGS/shard-%A_%a.log" "${SBATCH_ARGS[@]}" \
    "${SBATCH_GPU_ARGS[@]}" "${SHARD_ARGS[@]}" \
    "$SLURM_SCRIPTS_DIR/bench-task.sh" shard "$GBR_BIN" "$TASKS" "$OUTDIR" "$SCENE" "${BENCH_ARGS[@]}")"
echo "$ARRAY"
MERGE="$(submit --job-name=gbr-bench-merge --dependency="afterok:$ARRAY" --kill-on-invalid-dep=yes \
    --output="$LOGS/merge-%j.log" "${SBATCH_ARGS[@]}" \
    "$SLURM_SCRIPTS_DIR/bench-task.sh" merge "$GBR_BIN" "$TASKS" "$OUTDIR")" || {
    scancel "$ARRAY" 2>/dev/null || true
    exit 1
}
echo "$MERGE"
echo "$SCRIPT_NAME: job $ARRAY: $TASKS shards, then job $MERGE merges them into $OUTDIR; logs in $LOGS" >&2
((WAIT)) || exit 0

wait_for_jobs "$ARRAY" "$MERGE"
status=0
failed_tasks "$ARRAY" "$LOGS/shard-${ARRAY}_%a.log" || status=1
failed_tasks "$MERGE" "$LOGS/merge-$MERGE.log" || status=1
if [[ ! -f "$OUTDIR/bench.json" ]]; then
    echo "$SCRIPT_NAME: no $OUTDIR/bench.json" >&2
    status=1
fi
((status)) || echo "$SCRIPT_NAME: $OUTDIR/bench.json, bench.csv and the plots written from $TASKS shards" >&2
exit "$status"
