#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build everything with warnings as
# errors, run the whole test suite through CTest; then the hardening stages of
# docs/hardening.md: the test suite under ASan + UBSan + LSan (scripts/sanitize.sh) and the
# fuzzers (scripts/fuzz.sh). Each stage prints its wall-clock seconds; the first failing
# stage ends the run.
#   GBR_STAGES="ci sanitize fuzz"  the stages to run (default: all three, in this order)
#   GBR_SANITIZE_TESTS=REGEX       CTest tests of the sanitizer stage, and
#   GBR_SANITIZE_EXCLUDE=REGEX     those it leaves out (defaults below)
#   FUZZ_SECONDS=N                 seconds per fuzz target (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."

# The sanitizer stage runs every unit and CLI test and the GL tests on one backend (EGL): the
# OSMesa runs repeat the same gbr code through another context front end and would add about
# half again to the stage. Also left out: the shader-variant test, whose time (150 s under
# ASan) goes to running glslangValidator, not gbr code. docs/hardening.md has the timings.
export GBR_SANITIZE_TESTS="${GBR_SANITIZE_TESTS:-^(unit|egl|cli)\.}"
export GBR_SANITIZE_EXCLUDE="${GBR_SANITIZE_EXCLUDE:-ShaderVariants\.EveryVariantCompilesWithGlslangValidator}"

STAGES=(${GBR_STAGES:-ci sanitize fuzz})
TIMES=()
summary() {
    ((${#TIMES[@]})) || return 0
    echo "test.sh: stage times:"
    printf '  %s\n' "${TIMES[@]}"
}
trap summary EXIT

stage_ci() {
    bash scripts/install-deps.sh
    cmake --preset ci
    cmake --build --preset ci -j"$(nproc)"
    # llvmpipe uses every core per context; two test processes at a time share them well.
    LP_NUM_THREADS="${LP_NUM_THREADS:-2}" ctest --preset ci -j2
}
stage_sanitize() { bash scripts/sanitize.sh; }
stage_fuzz() { FUZZ_SECONDS="${FUZZ_SECONDS:-60}" bash scripts/fuzz.sh; }

for stage in "${STAGES[@]}"; do
    if ! declare -F "stage_$stage" >/dev/null; then
        echo "test.sh: unknown stage '$stage' (known: ci sanitize fuzz)" >&2
        exit 2
    fi
    echo "=== test.sh: stage $stage"
    start=$SECONDS
    rc=0
    "stage_$stage" || rc=$?
    note=""
    ((rc == 0)) || note="  FAILED (exit $rc)"
    TIMES+=("$(printf '%-9s %5d s' "$stage" $((SECONDS - start)))$note")
    ((rc == 0)) || exit "$rc"
done
