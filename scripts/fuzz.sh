#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang-16, ASan + UBSan) and runs each for
# FUZZ_SECONDS (default 60) from a seed corpus built at run time (tests/fuzz/make_corpus.sh).
# Fails when any target finds a crash, a leak, undefined behaviour, a timeout, an
# out-of-memory or a broken property (tests/fuzz/fuzz_inputs.h); the input that did it is
# left in build/fuzz/findings/. Prints executions per second and total executions per target.
#   FUZZ_SECONDS=N       time per target
#   FUZZ_TARGETS="a b"   a subset of: scene_json gltf glb image
#   FUZZ_JOBS=N          targets fuzzed at a time (default: the number of cores)
#   FUZZ_KEEP_CORPUS=1   keep the corpus of earlier runs (grown by those runs) instead of
#                        starting again from the seeds
# docs/hardening.md explains what is fuzzed and what to do with a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE_DIR="$PWD"
SECONDS_EACH="${FUZZ_SECONDS:-60}"
TARGETS=(${FUZZ_TARGETS:-scene_json gltf glb image})

bash scripts/install-deps.sh --fuzz
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

RUN="$SOURCE_DIR/build/fuzz/run"
FINDINGS="$SOURCE_DIR/build/fuzz/findings"
[[ "${FUZZ_KEEP_CORPUS:-0}" == 1 ]] || rm -rf "$RUN"
mkdir -p "$RUN/seeds" "$FINDINGS"
bash tests/fuzz/make_corpus.sh "$RUN/seeds" "$SOURCE_DIR" "$SOURCE_DIR/../shared/gltf-samples"

# Symbolized stacks; UBSan reports abort (the build has -fno-sanitize-recover too).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
if [[ -x /usr/lib/llvm-16/bin/llvm-symbolizer ]]; then
    export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-16/bin/llvm-symbolizer
fi

dictionary() {
    case "$1" in
        scene_json) echo "-dict=tests/fuzz/scene_json.dict" ;;
        gltf | glb) echo "-dict=tests/fuzz/gltf.dict" ;;
    esac
}

# One libFuzzer process per core: the targets are independent and single-threaded, so two at
# a time on two cores give each the same executions per second as one alone, in half the time.
JOBS="${FUZZ_JOBS:-$(nproc)}"
run_target() {  # run_target NAME: fuzzes one target; its exit status is libFuzzer's
    local target="$1"
    local corpus="$RUN/corpus-$target"
    mkdir -p "$corpus"
    # -timeout: one input taking this long is a hang. -rss_limit_mb: the largest image the
    # limits allow (16384^2 RGBA float, 4 GiB) is not decoded from a fuzz input, so 2.5 GiB
    # of resident memory already means an allocation that was not bounded.
    "build/fuzz/tests/fuzz/fuzz_$target" -max_total_time="$SECONDS_EACH" -timeout=25 -rss_limit_mb=2560 \
        -print_final_stats=1 -artifact_prefix="$FINDINGS/$target-" $(dictionary "$target") \
        "$corpus" "$RUN/seeds/$target" >"$RUN/$target.log" 2>&1
}
for target in "${TARGETS[@]}"; do
    while (($(jobs -rp | wc -l) >= JOBS)); do wait -n || true; done
    echo "fuzz: $target for ${SECONDS_EACH}s"
    rm -f "$RUN/$target.rc"
    { rc=0; run_target "$target" || rc=$?; echo "$rc" >"$RUN/$target.rc"; } &
done
wait

status=0
summary=()
for target in "${TARGETS[@]}"; do
    rc="$(cat "$RUN/$target.rc" 2>/dev/null || echo 1)"
    log="$RUN/$target.log"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    peak=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
    units=$(find "$RUN/corpus-$target" -type f | wc -l)
    line=$(printf '%-10s %10s exec/s %12s execs %6s MiB peak %6s corpus units' \
        "$target" "${rate:-?}" "${execs:-?}" "${peak:-?}" "$units")
    if ((rc != 0)); then
        status=1
        line+="  FINDING (exit $rc)"
        echo "fuzz: $target found a problem; the end of its log:"
        grep -vE '^#[0-9]+' "$log" | tail -60 | sed 's/^/  | /'
    fi
    summary+=("$line")
done

echo "fuzz summary (${SECONDS_EACH}s per target):"
printf '  %s\n' "${summary[@]}"
if ((status)); then
    echo "fuzz: findings are in $FINDINGS (replay: build/fuzz/tests/fuzz/fuzz_TARGET FILE)"
fi
exit "$status"
