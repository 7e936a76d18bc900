#!/usr/bin/env bash
# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (the `asan`
# preset: GCC, Debug), LeakSanitizer checking every process at exit. Fails when a test fails
# or when any sanitizer reported anything, even in a test that passed: reports go to one file
# per process, so a CLI test that expects exit 1 cannot mistake a report for its error.
#   GBR_SANITIZE_TESTS=REGEX    runs only the CTest tests matching REGEX, and
#   GBR_SANITIZE_EXCLUDE=REGEX  leaves out those matching REGEX (scripts/test.sh sets both;
#                               docs/hardening.md says which and why)
# Leaks inside Mesa are not gbr's: tests/sanitizers/lsan.supp suppresses them, one commented
# entry per library, and the DRI driver is preloaded (below) so that its globals stay visible.
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE_DIR="$PWD"

bash scripts/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"

REPORTS="$SOURCE_DIR/build/asan/sanitizer-reports"
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
export ASAN_OPTIONS="detect_leaks=1:log_path=$REPORTS/asan:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:log_path=$REPORTS/ubsan"
export LSAN_OPTIONS="suppressions=$SOURCE_DIR/tests/sanitizers/lsan.supp:print_suppressions=0"
# EGL opens Mesa's DRI driver with dlopen and closes it at exit, before LeakSanitizer runs:
# what the driver's globals pointed to then looks leaked, from frames in unmapped code that
# name no library (so no suppression could match them). Preloading the driver keeps it
# mapped and its globals remain roots. The ASan runtime then is not the first library, which
# verify_asan_link_order=0 accepts (the preload defines no allocator functions).
driver="$(compgen -G '/usr/lib/*/dri/swrast_dri.so' | head -1 || true)"
if [[ -n "$driver" ]]; then
    export LD_PRELOAD="$driver${LD_PRELOAD:+:$LD_PRELOAD}"
    ASAN_OPTIONS+=":verify_asan_link_order=0"
fi
# llvmpipe uses every core per context; two test processes at a time share them well.
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

select=()
[[ -n "${GBR_SANITIZE_TESTS:-}" ]] && select+=(-R "$GBR_SANITIZE_TESTS")
[[ -n "${GBR_SANITIZE_EXCLUDE:-}" ]] && select+=(-E "$GBR_SANITIZE_EXCLUDE")
status=0
# Sanitized code runs 2-5x slower; the longest GL tests need more than the ci preset's 600 s.
ctest --test-dir build/asan -j2 --output-on-failure --timeout 1500 "${select[@]}" || status=1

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
