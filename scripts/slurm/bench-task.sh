#!/usr/bin/env bash
# The jobs of bench-sweep.sh (sbatch copies this script at submission; it needs nothing else
# of the repository):
#   bench-task.sh shard GBR TASKS OUTDIR SCENE [GBR_BENCH_OPTIONS...]
#       array task k runs shard k+1 of TASKS of 'gbr bench SCENE --sweep OPTIONS' into
#       OUTDIR/shards/k+1 (written atomically: a requeued shard simply runs again)
#   bench-task.sh merge GBR TASKS OUTDIR
#       joins OUTDIR/shards/1..TASKS into OUTDIR (bench.json, bench.csv, the plots)
set -euo pipefail
MODE="$1" GBR="$2" TASKS="$3" OUTDIR="$4"
shift 4
echo "bench-task: $MODE (job ${SLURM_JOB_ID:-?}, task ${SLURM_ARRAY_TASK_ID:-none}), restart ${SLURM_RESTART_COUNT:-0}, on $(hostname), $(date -u +%FT%T.%3NZ)"
# On a CPU node llvmpipe may start a thread per core of the whole machine; a task that asked
# for --cpus-per-task gets that many, unless LP_NUM_THREADS says otherwise.
if [[ -z "${LP_NUM_THREADS:-}" && -n "${SLURM_CPUS_PER_TASK:-}" ]]; then
    export LP_NUM_THREADS="$SLURM_CPUS_PER_TASK"
fi
case "$MODE" in
    shard)
        SCENE="$1"
        shift
        SHARD=$((${SLURM_ARRAY_TASK_ID:-0} + 1))
        "$GBR" bench "$SCENE" --sweep "$@" --shard "$SHARD/$TASKS" --out "$OUTDIR/shards/$SHARD" ;;
    merge)
        shards=()
        for ((shard = 1; shard <= TASKS; ++shard)); do shards+=("$OUTDIR/shards/$shard"); done
        "$GBR" bench --merge "${shards[@]}" --out "$OUTDIR" ;;
    *) echo "bench-task: unknown mode $MODE" >&2; exit 2 ;;
esac
