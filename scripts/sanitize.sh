#!/usr/bin/env bash
# The test suite, built once with AddressSanitizer and UndefinedBehaviorSanitizer (the `ci`
# preset: GCC, Debug config at -O1 -g1, warnings as errors), LeakSanitizer checking every
# process at exit. Fails when a test fails or when any sanitizer reported anything, even in
# a test that passed: reports go to one file per process, so a CLI test that expects exit 1
# cannot mistake a report for its error.
#   GBR_TESTS=REGEX          runs only the CTest tests matching REGEX
#   GBR_TESTS_EXCLUDE=REGEX  leaves out those matching REGEX
#   GBR_ALL_BACKENDS=1       also the OSMesa copies of every GL test (label osmesa-full),
#                            which CI leaves out (tests/CMakeLists.txt says why)
#   GBR_PRESET=NAME          another configure preset (e.g. `asan`: -O0 with full debug info)
# Leaks inside Mesa are not gbr's: tests/sanitizers/lsan.supp suppresses them, one commented
# entry per library, and the DRI driver is preloaded (below) so that its frames stay mapped.
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE_DIR="$PWD"
PRESET="${GBR_PRESET:-ci}"

bash scripts/install-deps.sh
cmake --preset "$PRESET" >/dev/null
cmake --build --preset "$PRESET" -j"$(nproc)"
BUILD_DIR="$(sed -n 's/^CMAKE_CACHEFILE_DIR:INTERNAL=//p' "build/$PRESET/CMakeCache.txt" 2>/dev/null || true)"
BUILD_DIR="${BUILD_DIR:-build/$PRESET}"

REPORTS="$BUILD_DIR/sanitizer-reports"
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
export ASAN_OPTIONS="detect_leaks=1:log_path=$REPORTS/asan:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:log_path=$REPORTS/ubsan"
export LSAN_OPTIONS="suppressions=$SOURCE_DIR/tests/sanitizers/lsan.supp:print_suppressions=0"
# EGL opens Mesa's DRI driver with dlopen and closes it at exit, before LeakSanitizer runs:
# what the driver's globals pointed to then looks leaked, from frames in unmapped code that
# name no library (so no suppression could match them). Preloading the driver keeps it
# mapped, its globals remain roots, and the frames of what it does leak name swrast_dri.so
# (which lsan.supp suppresses). The ASan runtime then is not the first library, which
# verify_asan_link_order=0 accepts (the preload defines no allocator functions).
driver="$(compgen -G '/usr/lib/*/dri/swrast_dri.so' | head -1 || true)"
if [[ -n "$driver" ]]; then
    export LD_PRELOAD="$driver${LD_PRELOAD:+:$LD_PRELOAD}"
    ASAN_OPTIONS+=":verify_asan_link_order=0"
fi
# llvmpipe uses every core per context; two test processes at a time share them well.
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

select=()
[[ "${GBR_ALL_BACKENDS:-0}" == 1 ]] || select+=(-LE osmesa-full)
[[ -n "${GBR_TESTS:-}" ]] && select+=(-R "$GBR_TESTS")
[[ -n "${GBR_TESTS_EXCLUDE:-}" ]] && select+=(-E "$GBR_TESTS_EXCLUDE")
status=0
# Sanitized code runs slower than Release; the longest GL tests need more than 600 s there.
ctest --test-dir "$BUILD_DIR" -j2 --output-on-failure --timeout 1500 "${select[@]}" || status=1

reports=("$REPORTS"/*)
if [[ -e "${reports[0]}" ]]; then
    echo "sanitize: ${#reports[@]} sanitizer report(s):"
    for r in "${reports[@]}"; do
        echo "=== $r"
        head -80 "$r"
    done
    status=1
fi
((status == 0)) && echo "sanitize: no failures, no sanitizer reports"
exit "$status"
