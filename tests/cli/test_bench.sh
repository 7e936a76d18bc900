#!/usr/bin/env bash
# gbr bench smoke test at a tiny size (not a timing: speed is measured by the benchmark
# itself, never asserted): the outputs exist and parse, every row has evaluated pairs >= the
# oracle's pairs (a strategy cannot evaluate fewer lights than reach the pixels), auto's
# choice is reported, --budget-s skips a row with a note, bad options exit 2.
source "$(dirname "$0")/lib.sh" "$@"

expect_exit 0 "bench at 64x36" -- "$GBR" bench --size 64x36 --lights 4,64 --frames 2 --warmup 1 --out "$WORK/b" --quiet
for f in bench.json bench.csv; do [[ -s "$WORK/b/$f" ]] && pass "$f written" || fail "$f missing"; done
python3 - "$WORK/b/bench.json" <<'PY' && pass "rows parse; evaluated >= oracle; auto reported" || fail "bench.json rows"
import json, sys
doc = json.load(open(sys.argv[1]))
rows = doc["rows"]
assert len(rows) == 10, len(rows)
assert {r["strategy"] for r in rows} == {"forward", "deferred-naive", "volumes", "tiled", "clustered"}
for r in rows:
    assert not r["skipped"], r
    assert r["evaluated_pairs"] >= r["oracle_pairs"] > 0, r
    assert r["median_ms"] > 0 and r["min_ms"] <= r["median_ms"] <= r["max_ms"], r
    assert r["auto_choice"] in ("forward", "deferred-naive", "volumes", "tiled", "clustered"), r
PY
[[ "$(head -1 "$WORK/b/bench.csv")" == strategy,lights,* ]] && pass "csv header" || fail "csv header"

expect_exit 0 "a tiny budget skips rows" -- "$GBR" bench --size 64x36 --lights 4,4096 --strategies forward --frames 1 --warmup 0 --budget-s 0.000001 --out "$WORK/c"
expect_stdout "skipped: estimated" "the skipped row says why"
expect_exit 2 "unknown strategy" -- "$GBR" bench --strategies nope --out "$WORK/d"
expect_exit 2 "bad light count" -- "$GBR" bench --lights 0 --out "$WORK/d"

finish
