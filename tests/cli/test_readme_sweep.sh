# The README's `gbr bench ... --sweep` example (issue 23, item 9) must show a trade-off: on the
# showcase every one of its 20 rows had the same error, so the sweep said nothing. The test
# runs the README's own line, made quick (160x90, one frame, one strategy, the error at 160x90),
# and wants at least three different errors among its rows (layout and cutoff both matter).
source "$(dirname "$0")/lib.sh" "$@"
line=$(grep -E '^gbr bench .*--sweep' "$SOURCE_DIR/README.md" | head -1)
[[ -n "$line" ]] || { fail "README.md has no 'gbr bench ... --sweep' line"; finish; }
echo "README: $line"
read -ra args <<< "${line%%#*}"
# quick SWEEP_ARGS...: the README's arguments after "gbr bench", with scene paths made absolute,
# the README's own --size, --frames and --strategies dropped, and a small run's settings added.
quick() {
    local out=() i
    for ((i = 1; i <= $#; ++i)); do
        local a="${!i}"
        case "$a" in
            --size|--frames|--strategies|--error-size|--out) ((i++)); continue ;;
            scenes/*) a="$SOURCE_DIR/$a" ;;
        esac
        out+=("$a")
    done
    QUICK=("${out[@]}" --size 160x90 --error-size 160x90 --frames 1 --warmup 0 --strategies tiled --quiet)
}
# distinct BENCH_JSON: prints the rows and their distinct relative RMSEs; true with 8 rows or more
# and at least three different errors.
distinct() {
    python3 - "$1" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
errors = sorted({round(r["error"]["relative_rmse"], 9) for r in rows if r.get("error")})
print("%d rows, distinct relative RMSE: %s" % (len(rows), ", ".join("%.3g" % e for e in errors)))
sys.exit(0 if len(rows) >= 8 and len(errors) >= 3 else 1)
PY
}
quick "${args[@]:2}"
expect_exit 0 "the README's sweep runs" -- "$GBR" bench "${QUICK[@]}" --out "$WORK/sweep"
distinct "$WORK/sweep/bench.json" && pass "the README's sweep shows different errors" ||
    fail "the README's sweep shows fewer than three errors"

# The self-check: the old example, on the showcase, must fail the same check.
quick scenes/showcase.json --sweep
expect_exit 0 "the old example's sweep runs" -- "$GBR" bench "${QUICK[@]}" --out "$WORK/old"
distinct "$WORK/old/bench.json" && fail "self-check: the showcase's sweep passes the check" ||
    pass "self-check: the showcase's sweep fails the check"
finish
