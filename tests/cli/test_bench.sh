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
[[ "$(head -1 "$WORK/b/bench.csv")" == strategy,layout,cutoff,lights,* ]] && pass "csv header" || fail "csv header"

# --sweep (implies --error): every layout x cutoff x strategy, each measured against the exact
# reference at --error-size. Bounds: the full layout at cutoff 0 is float against double,
# measured 2e-6 relative RMSE on this scene (bound 1e-4: 50x, the stress suite's loosest
# written bound); the compact layout keeps <= 16 bytes per pixel (SPEC 5) and stays within
# 1e-3 (measured 2e-5 to 4e-5: 16-bit normal and albedo); a larger EPS never lowers the error
# of the same strategy and layout by more than rounding (1e-6 relative).
expect_exit 0 "bench --sweep at 64x36" -- "$GBR" bench --size 64x36 --lights 16 --frames 1 --warmup 0 --sweep --error-size 48x27 --strategies deferred-naive,clustered --out "$WORK/s" --quiet
python3 - "$WORK/s/bench.json" <<'PY' && pass "sweep rows: every layout x cutoff x strategy, errors within bounds" || fail "sweep rows"
import json, sys
doc = json.load(open(sys.argv[1]))
rows = doc["rows"]
assert len(rows) == 2 * 4 * 2, len(rows)
assert {(r["layout"], r["cutoff"]) for r in rows} == {(l, c) for l in ("full", "compact") for c in (0, 1e-4, 1e-3, 1e-2)}
for r in rows:
    e = r["error"]
    assert e is not None and e["compared_pixels"] > 0, r
    assert e["nan_pixels"] == 0 and e["inf_pixels"] == 0, r
    if r["layout"] == "full" and r["cutoff"] == 0:
        assert e["relative_rmse"] <= 1e-4, r
    if r["layout"] == "compact":
        assert r["gbuffer_bytes_per_pixel"] <= 16, r
        assert e["relative_rmse"] <= 1e-3, r
by = {(r["strategy"], r["layout"], r["cutoff"]): e for r in rows for e in [r["error"]]}
for (s, l, c), e in by.items():
    if c > 0:
        assert e["relative_rmse"] >= by[(s, l, 0)]["relative_rmse"] * (1 - 1e-6) - 1e-9, (s, l, c)
PY
expect_exit 2 "bad --cutoffs" -- "$GBR" bench --sweep --cutoffs 0,2 --out "$WORK/d"
expect_exit 2 "bad --layouts" -- "$GBR" bench --sweep --layouts full,tiny --out "$WORK/d"
expect_exit 2 "bad --error-size" -- "$GBR" bench --error --error-size 0x5 --out "$WORK/d"

expect_exit 0 "a tiny budget skips rows" -- "$GBR" bench --size 64x36 --lights 4,4096 --strategies forward --frames 1 --warmup 0 --budget-s 0.000001 --out "$WORK/c"
expect_stdout "skipped: estimated" "the skipped row says why"
expect_exit 2 "unknown strategy" -- "$GBR" bench --strategies nope --out "$WORK/d"
expect_exit 2 "bad light count" -- "$GBR" bench --lights 0 --out "$WORK/d"

finish
