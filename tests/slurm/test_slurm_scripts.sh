# scripts/slurm/ on a one-node Slurm cluster that this test starts and stops itself
# (one_node_cluster.sh: everything in a private folder, every daemon stopped by its PID, on
# failure paths too). Skips (exit 77) with the reason where Slurm cannot start: not root, or
# slurm-wlm / munge missing. Usage: bash test_slurm_scripts.sh GBR SOURCE_DIR
#   1. the scripts' usage errors (no cluster needed)
#   2. 24 frames at 320x180 of the animated many-lights scene in 4 tasks while task 1 is
#      requeued mid-run: it resumes (its restart skips the frames it had written); every frame
#      exists once, nothing else (no temporary), each bit-identical (cmp) to a local 'gbr
#      render --frames' of the same frames
#   3. an 8-shard sweep merged equals a local 'gbr bench --sweep' with the same options, every
#      column but the timings
#   4. a bad scene: --wait exits non-zero and names the failed task's log
#   5. nothing left running once the cluster is stopped
source "$(dirname "$0")/../cli/lib.sh" "$@"
source "$(dirname "$0")/one_node_cluster.sh"
source "$SOURCE_DIR/scripts/slurm/lib.sh"  # field
SCRIPTS="$SOURCE_DIR/scripts/slurm"
SCENE="$SOURCE_DIR/scenes/many-lights.json"
export GBR

if why="$(slurm_cluster_unavailable)"; then
    echo "SKIP: no one-node Slurm cluster here: $why"
    exit 77
fi
trap 'slurm_cluster_stop; rm -rf "$WORK"' EXIT
trap 'exit 143' TERM INT HUP  # killed (a CTest timeout): the EXIT trap still stops the cluster

# seconds_since START_US: the wall time since START_US (${EPOCHREALTIME/./}), in seconds.
now_us() { echo "${EPOCHREALTIME/./}"; }
seconds_since() { awk -v us=$(($(now_us) - $1)) 'BEGIN { printf "%.2f", us / 1e6 }'; }
TEST_START=$(now_us)

# --- 1. usage errors, before any job is submitted
for script in render-frames bench-sweep; do
    expect_exit 0 "$script.sh --help" -- bash "$SCRIPTS/$script.sh" --help
    expect_stdout "^usage: $script.sh" "$script.sh --help prints the usage"
    expect_exit 2 "$script.sh refuses an unknown option" -- bash "$SCRIPTS/$script.sh" --bogus
    expect_stderr "unknown option --bogus" "$script.sh names the unknown option"
done
# Every option --help lists is accepted (with a value 1 where it takes one, the missing SCENE
# is then the only complaint).
for script in render-frames bench-sweep; do
    unknown=()
    for option in $(bash "$SCRIPTS/$script.sh" --help | grep -oE '^  (-[a-zA-Z], )?--[a-z-]+' | grep -oE -- '--[a-z-]+'); do
        [[ "$option" == --help ]] && continue
        bash "$SCRIPTS/$script.sh" "$option" 1 2>&1 | grep -q "unknown option" && unknown+=("$option")
    done
    ((${#unknown[@]} == 0)) && pass "$script.sh accepts every option its --help lists" ||
        fail "$script.sh --help lists options it refuses: ${unknown[*]}"
done
expect_exit 2 "render-frames.sh refuses a backwards range" -- \
    bash "$SCRIPTS/render-frames.sh" "$SCENE" 5:2 "$WORK/x/f.####.exr"
expect_stderr "A is after B" "the message says what is wrong with the range"
expect_exit 2 "render-frames.sh refuses a pattern without ####" -- \
    bash "$SCRIPTS/render-frames.sh" "$SCENE" 0:2 "$WORK/x/f.exr"
expect_exit 2 "render-frames.sh refuses a missing scene" -- \
    bash "$SCRIPTS/render-frames.sh" "$WORK/none.json" 0:2 "$WORK/x/f.####.exr"
expect_stderr "none.json: no such scene file" "the message names the scene"

start=$(now_us)
chmod 755 "$WORK"  # munged wants its socket's every parent folder searchable by all
slurm_cluster_start "$WORK/cluster" || { fail "the one-node cluster did not start"; finish; }
echo "cluster up in $(seconds_since "$start") s"

# frames_match DIR: DIR holds exactly the 24 frames f.0000.exr .. f.0023.exr (and the logs
# folder), nothing else, no hidden temporary, and each is bit-identical to the local one.
frames_match() {
    local dir="$1" what="$2" names want differ=()
    names="$(cd "$dir" && ls -A | grep -v '^logs$' | tr '\n' ' ')"
    want="$(cd "$WORK/local" && ls -A | tr '\n' ' ')"
    [[ "$names" == "$want" ]] && pass "$what: the 24 frames, once each, nothing else" ||
        fail "$what: the folder holds [$names], expected [$want]"
    for f in "$WORK"/local/*.exr; do
        cmp -s "$f" "$dir/$(basename "$f")" || differ+=("$(basename "$f")")
    done
    ((${#differ[@]} == 0)) && pass "$what: every frame bit-identical to the local render" ||
        fail "$what: frames differ from the local render: ${differ[*]}"
}

# --- 2. 24 frames locally in one run (the reference), then through the cluster in 4 tasks
# while task 1 is requeued once it has written its first frame (f.0001). The ratio of the two
# times without a requeue is tests/slurm/measure_overhead.sh's (docs/scale-out.md).
# Not --quiet: the tasks' logs get gbr's line per frame (written, or complete and skipped).
RENDER=(--size 320x180)
mkdir "$WORK/local"
start=$(now_us)
expect_exit 0 "a local gbr render --frames 0:23" -- \
    "$GBR" render "$SCENE" --frames 0:23 -o "$WORK/local/f.####.exr" "${RENDER[@]}"
echo "24 frames at 320x180 locally: $(seconds_since "$start") s"
(($(ls "$WORK/local" | wc -l) == 24)) || fail "the local render wrote $(ls "$WORK/local" | wc -l) frames, not 24"

start=$(now_us)
bash "$SCRIPTS/render-frames.sh" --tasks 4 --wait --render-args "${RENDER[*]}" \
    "$SCENE" 0:23 "$WORK/requeue/f.####.exr" >"$WORK/requeue.out" 2>"$WORK/requeue.err" &
waiter=$!
job=""
until [[ -n "$job" ]] || ! kill -0 "$waiter" 2>/dev/null; do
    sleep 0.05; job="$(head -1 "$WORK/requeue.out" 2>/dev/null || true)"
done
[[ "$job" =~ ^[0-9]+$ ]] && pass "the first line is the job id ($job)" || fail "the first line is not a job id: '$job'"
until [[ -e "$WORK/requeue/f.0001.exr" ]] || ! kill -0 "$waiter" 2>/dev/null; do sleep 0.02; done
# task_state: the JobState of task 1.
task_state() { field JobState "$(scontrol -o show job "${job}_1" 2>/dev/null)"; }
echo "task 1 is $(task_state), $(ls "$WORK/requeue" | grep -c exr) frames in the folder: requeue"
if scontrol requeue "${job}_1"; then
    # A requeued job waits about 2 minutes (Reason=BeginTime) unless it is moved to start now,
    # which the controller accepts only once it is pending again.
    deadline=$((SECONDS + 30))
    until [[ "$(task_state)" == PENDING ]] || ((SECONDS > deadline)); do sleep 0.05; done
    scontrol update jobid="${job}_1" StartTime=now || fail "scontrol update StartTime=now refused"
else
    fail "scontrol requeue ${job}_1 refused"
fi
wait "$waiter" && pass "render-frames.sh --wait across a requeue exits 0" ||
    { fail "render-frames.sh --wait across a requeue failed"; sed 's/^/  | /' "$WORK/requeue.err"; }
echo "24 frames at 320x180 through the cluster, one task requeued: $(seconds_since "$start") s"
frames_match "$WORK/requeue" "4 tasks, one requeued"
log="$WORK/requeue/logs/render-${job}_1.log"
grep -q "restart 1" "$log" && pass "task 1 ran again (restart 1 in its log)" ||
    fail "task 1's log shows no restart"
# The proof of a resume: the second run skipped some of task 1's frames and rendered others.
second_run="$(sed -n '/restart 1/,$p' "$log")"
if grep -q "already complete, skipped" <<<"$second_run" && grep -q ": wrote " <<<"$second_run"; then
    pass "task 1 resumed: its second run skipped the frames it had and rendered the rest"
else
    echo "note: task 1's first run had written all or none of its frames: the restart proves less"
fi
sed 's/^/  | /' "$log"

# --- 3. 8 shards of a sweep, merged, against the same sweep run locally
# The showcase at 160x90, one strategy, one frame a row: its 8 rows (layout x cutoff), one a
# shard, in seconds; the many-lights scene's sweep takes three times as long for the same check.
BENCH=(--size 160x90 --error-size 160x90 --frames 1 --warmup 0 --strategies tiled --quiet)
BENCH_SCENE="$SOURCE_DIR/scenes/showcase.json"
start=$(now_us)
expect_exit 0 "a local gbr bench --sweep" -- "$GBR" bench "$BENCH_SCENE" --sweep "${BENCH[@]}" --out "$WORK/bench-local"
echo "local sweep: $(seconds_since "$start") s"
start=$(now_us)
expect_exit 0 "bench-sweep.sh --tasks 8 --wait" -- \
    bash "$SCRIPTS/bench-sweep.sh" --tasks 8 --wait "$BENCH_SCENE" "$WORK/bench-farm" -- "${BENCH[@]}"
echo "cluster sweep: $(seconds_since "$start") s"
for f in bench.json bench.csv; do
    [[ -s "$WORK/bench-farm/$f" ]] && pass "the merge wrote $f" || fail "the merge wrote no $f"
done
python3 "$(dirname "$0")/same_rows.py" "$WORK/bench-local/bench.json" "$WORK/bench-farm/bench.json" &&
    pass "the merged rows equal the local sweep's (timings aside)" ||
    fail "the merged rows differ from the local sweep's"
# Self-check: the comparison sees a changed pair count (and ignores a changed timing).
python3 - "$WORK/bench-farm/bench.json" "$WORK/changed.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["rows"][-1]["median_ms"] += 1.0
doc["rows"][-1]["evaluated_pairs"] += 1
json.dump(doc, open(sys.argv[2], "w"))
PY
python3 "$(dirname "$0")/same_rows.py" "$WORK/bench-local/bench.json" "$WORK/changed.json" >/dev/null &&
    fail "self-check: same_rows.py misses a changed evaluated_pairs" ||
    pass "self-check: same_rows.py sees a changed evaluated_pairs"

# --- 4. a bad scene fails its tasks, and --wait says which log to read
printf '{"format": "gbr-scene/1", "lights": 3}\n' >"$WORK/bad.json"
expect_exit 1 "render-frames.sh --wait on a bad scene" -- \
    bash "$SCRIPTS/render-frames.sh" --tasks 2 --wait "$WORK/bad.json" 0:3 "$WORK/bad/f.####.exr"
expect_stderr "task 0 of job [0-9]+ ended FAILED \(exit 2:0\): log $WORK/bad/logs/render-[0-9]+_0.log" \
    "the message names task 0's log"
bad_log="$(grep -oE "$WORK/bad/logs/render-[0-9]+_0.log" "$WORK/err.txt" | head -1)"
grep -q "bad.json" "$bad_log" 2>/dev/null && pass "the log holds gbr's message naming the scene" ||
    fail "the log $bad_log lacks gbr's message"

# --- 5. nothing left: no job, and no process once the daemons are stopped
[[ -z "$(squeue -h 2>&1)" ]] && pass "no job left in the queue" || fail "jobs left: $(squeue -h 2>&1)"
# Self-check of the scan below: while the cluster runs it finds the three daemons.
running="$(slurm_cluster_processes)"
for daemon in munged slurmctld slurmd; do
    grep -qE "^[0-9]+ $daemon " <<<"$running" && pass "self-check: the process scan finds $daemon" ||
        fail "self-check: the process scan misses $daemon: [$running]"
done
start=$(now_us)
slurm_cluster_stop
echo "cluster stopped in $(seconds_since "$start") s"
left="$(slurm_cluster_processes)"
[[ -z "$left" ]] && pass "no daemon or job process left" || fail "processes left: $left"
echo "test wall time: $(seconds_since "$TEST_START") s"
finish
