# Shared by the CLI tests: sourced, not run (CTest only runs tests/cli/test_*.sh).
# Usage in a test: source "$(dirname "$0")/lib.sh" "$@"
set -uo pipefail
GBR="$1"
SOURCE_DIR="$2"
GLTF_SAMPLES="${3:-}"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
FAILURES=0

fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }
pass() { echo "ok: $*"; }

# expect_exit CODE DESCRIPTION -- COMMAND...: runs COMMAND, checks its exit status.
expect_exit() {
    local want="$1" what="$2"; shift 3
    "$@" >"$WORK/out.txt" 2>"$WORK/err.txt"
    local got=$?
    if [[ "$got" == "$want" ]]; then pass "$what (exit $got)"; else
        fail "$what: exit $got, expected $want"; sed 's/^/  | /' "$WORK/err.txt" | head -20; fi
}

# expect_stderr PATTERN DESCRIPTION: the last command's stderr matches PATTERN (grep -E).
expect_stderr() {
    if grep -qE -- "$1" "$WORK/err.txt"; then pass "$2"; else
        fail "$2: stderr lacks /$1/"; sed 's/^/  | /' "$WORK/err.txt" | head -20; fi
}
expect_stdout() {
    if grep -qE -- "$1" "$WORK/out.txt"; then pass "$2"; else
        fail "$2: stdout lacks /$1/"; sed 's/^/  | /' "$WORK/out.txt" | head -20; fi
}

finish() {
    if ((FAILURES)); then echo "$FAILURES check(s) failed"; exit 1; fi
    echo "all checks passed"; exit 0
}
