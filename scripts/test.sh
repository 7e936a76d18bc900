#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build, run the whole test suite. Three
# stages, each timed; the first failing stage ends the run (docs/hardening.md has the
# measurements and the reasons for the split):
#   suite    the CTest suite once, built with ASan + UBSan (LeakSanitizer at every exit) and
#            warnings as errors: every unit, CLI and viewer test and the GL tests on EGL, plus
#            the OSMesa smoke set (scripts/sanitize.sh)
#   release  the shipped Release build of gbr (-O3, warnings as errors), the checks a
#            sanitizer build cannot make (address-space limits) and the showcase render
#            (scripts/release-check.sh)
#   fuzz     the libFuzzer targets, FUZZ_SECONDS each (scripts/fuzz.sh)
#   GBR_STAGES="suite release fuzz"  the stages to run (default: all three, in this order)
#   GBR_TESTS=REGEX, GBR_TESTS_EXCLUDE=REGEX, GBR_ALL_BACKENDS=1  the suite's selection
#                                    (scripts/sanitize.sh)
#   FUZZ_SECONDS=N                   seconds per fuzz target (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."

STAGES=(${GBR_STAGES:-suite release fuzz})
TIMES=()
summary() {
    ((${#TIMES[@]})) || return 0
    echo "test.sh: stage times:"
    printf '  %s\n' "${TIMES[@]}"
}
trap summary EXIT

stage_suite() { bash scripts/sanitize.sh; }
stage_release() { bash scripts/release-check.sh; }
stage_fuzz() { FUZZ_SECONDS="${FUZZ_SECONDS:-60}" bash scripts/fuzz.sh; }

for stage in "${STAGES[@]}"; do
    if ! declare -F "stage_$stage" >/dev/null; then
        echo "test.sh: unknown stage '$stage' (known: suite release fuzz)" >&2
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
