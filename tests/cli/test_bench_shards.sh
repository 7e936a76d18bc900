#!/usr/bin/env bash
# gbr bench --shard K/N and --merge (SPEC 13, docs/cli.md "Sharded sweeps"): a tiny sweep run
# whole and as 3 shards merged has the same rows (every column but the timings, compared
# exactly: the rows render the same frames, and the error metrics come from the same reference);
# the shards partition the row set (rows i % 3 = K - 1); a missing shard, a shard given twice,
# overlapping shards and shards of another sweep are refused with the row or option named.
source "$(dirname "$0")/lib.sh" "$@"

SWEEP=(--size 32x18 --lights 2,8 --strategies deferred-naive,clustered --frames 1 --warmup 0
       --sweep --layouts full --cutoffs 0,1e-2 --error-size 16x9 --quiet)
expect_exit 0 "the whole sweep" -- "$GBR" bench "${SWEEP[@]}" --out "$WORK/whole"
for k in 1 2 3; do
    expect_exit 0 "shard $k/3" -- "$GBR" bench "${SWEEP[@]}" --shard $k/3 --out "$WORK/s$k"
done
expect_exit 0 "merge of the 3 shards" -- "$GBR" bench --merge "$WORK/s1" "$WORK/s3" "$WORK/s2" --out "$WORK/merged"
python3 - "$WORK" <<'PY' && pass "merged rows = whole rows (timings aside); shards interleave" || fail "merged rows"
import csv, json, sys
work = sys.argv[1]
load = lambda d: json.load(open("%s/%s/bench.json" % (work, d)))
whole, merged = load("whole"), load("merged")
TIMING = {"median_ms", "min_ms", "max_ms", "max_over_min", "readback_ms", "noisy", "pass_ms", "note"}
strip = lambda rows: [{k: v for k, v in r.items() if k not in TIMING} for r in rows]
assert len(whole["rows"]) == 8, len(whole["rows"])
assert strip(merged["rows"]) == strip(whole["rows"]), (strip(merged["rows"]), strip(whole["rows"]))
assert [r["index"] for r in merged["rows"]] == list(range(8))
assert merged["row_set"] == whole["row_set"] and merged["shard"] == {"index": 1, "count": 1}
for k in (1, 2, 3):
    assert [r["index"] for r in load("s%d" % k)["rows"]] == [i for i in range(8) if i % 3 == k - 1], k
# The CSV is written from the same rows: equal outside the timing columns.
read = lambda d: list(csv.DictReader(open("%s/%s/bench.csv" % (work, d))))
CSV_TIMING = {"median_ms", "min_ms", "max_ms", "readback_ms", "noisy", "passes"}
cut = lambda rows: [{k: v for k, v in r.items() if k not in CSV_TIMING} for r in rows]
assert cut(read("merged")) == cut(read("whole"))
assert len(read("merged")) == 8
PY
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    [[ -s "$WORK/merged/bench-lights.png" && -s "$WORK/merged/bench-error.png" ]] && pass "merge drew the plots" ||
        fail "merge drew no plots"
fi
[[ ! -e "$WORK/s1/bench-lights.png" ]] && pass "a shard draws no plots" || fail "a shard drew plots"

# Refusals, exit 2, naming what is wrong.
expect_exit 2 "a missing shard" -- "$GBR" bench --merge "$WORK/s1" "$WORK/s2" --out "$WORK/m2"
expect_stderr "2 of the 8 rows are in no shard given: row 2 \(shard 3/3\), 5 \(shard 3/3\)" "the missing rows are named"
expect_exit 2 "a shard given twice" -- "$GBR" bench --merge "$WORK/s1" "$WORK/s2" "$WORK/s2" "$WORK/s3" --out "$WORK/m3"
expect_stderr "s2/bench.json: shard 2/3 is given twice" "the duplicated shard is named"
# Shards that a run with other options would write, made from s1 and s3 (a bench run each would
# add seconds to the test and check nothing more): shard 1 of 2 of the same sweep, which holds
# rows 0, 2, 4, 6, and shard 3/3 of a sweep with another --tile-size.
python3 - "$WORK" <<'PY'
import json, os, sys
work = sys.argv[1]
def derive(source, target, change):
    doc = json.load(open("%s/%s/bench.json" % (work, source)))
    change(doc)
    os.makedirs("%s/%s" % (work, target))
    json.dump(doc, open("%s/%s/bench.json" % (work, target), "w"))
def half(doc):
    whole = json.load(open("%s/whole/bench.json" % work))
    doc["shard"] = {"index": 1, "count": 2}
    doc["rows"] = [r for r in whole["rows"] if r["index"] % 2 == 0]
derive("s1", "h1", half)
derive("s3", "other", lambda doc: doc["row_set"]["sweep"].update(tile_size=8))
PY
expect_exit 2 "overlapping shards" -- "$GBR" bench --merge "$WORK/s1" "$WORK/h1" --out "$WORK/m4"
expect_stderr "row 0 \(deferred-naive/full/0, 2 lights\) is in .*s1/bench.json and in .*h1/bench.json" "the duplicated row is named"
expect_exit 2 "shards of different sweeps" -- "$GBR" bench --merge "$WORK/s1" "$WORK/s2" "$WORK/other" --out "$WORK/m5"
expect_stderr "other/bench.json: from a different sweep than .*s1/bench.json \(tile_size 16 there, 8 here\)" "the differing option is named"
expect_exit 2 "a folder without bench.json" -- "$GBR" bench --merge "$WORK/s1" "$WORK/nothing" --out "$WORK/m6"
expect_stderr "nothing: no bench.json" "the empty folder is named"
mkdir -p "$WORK/fake" && echo '{"rows": []}' >"$WORK/fake/bench.json"
expect_exit 2 "a bench.json that is no shard" -- "$GBR" bench --merge "$WORK/fake" --out "$WORK/m7"
expect_stderr "fake/bench.json: not a gbr bench shard" "said"
expect_exit 2 "a run option with --merge" -- "$GBR" bench --merge "$WORK/s1" --lights 4 --out "$WORK/m8"
expect_stderr "--lights is a run option" "said"
expect_exit 2 "--out onto a shard's folder" -- "$GBR" bench --merge "$WORK/s1" "$WORK/s2" "$WORK/s3" --out "$WORK/s1"
[[ ! -e "$WORK/m2" && ! -e "$WORK/m3/bench.json" && ! -e "$WORK/m5/bench.json" ]] && pass "refused merges wrote nothing" ||
    fail "a refused merge wrote output"
for bad in 0/3 4/3 3 a/b 1/0 -1/3; do
    expect_exit 2 "--shard $bad" -- "$GBR" bench "${SWEEP[@]}" --shard="$bad" --out "$WORK/bad"
done
expect_stderr "expected K/N with 1 <= K <= N" "--shard: the message says the form"

finish
