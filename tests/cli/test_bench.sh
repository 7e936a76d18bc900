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
    # SPEC 9: the frame ends with the tonemapped image in GL memory; its readback is a column
    # of its own, not one of the frame's passes.
    # Where nothing after lighting reads the radiance, the lighting pass writes the display
    # image itself (deferred-naive, tiled, clustered) and no tonemap pass runs.
    fused = r["strategy"] in ("deferred-naive", "tiled", "clustered")
    assert ("tonemap" in r["pass_ms"]) != fused, r
    assert "present" not in r["pass_ms"] and "readback" not in r["pass_ms"], r
    assert r["readback_ms"] > 0, r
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
python3 - "$WORK/s/bench.json" "$WORK/s/bench.csv" <<'PY' && pass "no shadow axes without a shadow-casting light" || fail "shadow axes on a scene without shadows"
import json, sys
assert all("shadow_map" not in r and "shadow_error" not in r for r in json.load(open(sys.argv[1]))["rows"])
assert open(sys.argv[2]).readline().rstrip().endswith(",passes")
PY

# --sweep over a scene whose spot casts a shadow: map size x filter are axes, and each row
# counts GL's misclassified shadowed pixels against the reference's (a tiny sweep: 2 sizes x 2
# filters, one strategy, layout and cutoff). The bound: SPEC 4.5's 0.5 % of the compared pixels
# outside the band (measured: 8 and 14 misclassified with the 256 map, hard and pcf, 0 with
# 512, none outside the band; the maps' texels, 1.4 and 0.7 cm at the floor, are far below
# a pixel of this view).
cat >"$WORK/shadow.json" <<'JSON'
{ "format": "gbr-scene/1",
  "camera": { "position": [0, 4, 0.01], "target": [0, 0, 0] },
  "lights": [ { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "shadow": true } ],
  "objects": [ { "mesh": "plane", "scale": [6, 1, 6] },
               { "mesh": "cube", "translate": [0.3, 1, 0], "scale": [1.2, 0.05, 1.2] } ] }
JSON
expect_exit 0 "bench --sweep over a shadow-casting spot" -- "$GBR" bench "$WORK/shadow.json" --size 64x36 --frames 1 --warmup 0 --sweep --layouts full --cutoffs 0 --shadow-sizes 256,512 --error-size 64x36 --strategies deferred-naive --out "$WORK/sh" --quiet
python3 - "$WORK/sh/bench.json" "$WORK/sh/bench.csv" <<'PY' && pass "shadow sweep: map size x filter rows with misclassified pixels" || fail "shadow sweep rows"
import csv, json, sys
rows = json.load(open(sys.argv[1]))["rows"]
assert len(rows) == 4, len(rows)
assert {(r["shadow_map"], r["shadow_filter"]) for r in rows} == {(s, f) for s in (256, 512) for f in ("hard", "pcf")}
for r in rows:
    e = r["shadow_error"]
    assert e["compared_pixels"] > 0 and e["shadowed_pixels_reference"] > 0, r
    assert e["misclassified_outside_band"] <= e["misclassified_pixels"], r
    assert e["misclassified_outside_band"] <= 0.005 * e["compared_pixels"], r
table = list(csv.DictReader(open(sys.argv[2])))
assert [int(t["shadow_misclassified"]) for t in table] == [r["shadow_error"]["misclassified_pixels"] for r in rows]
PY
# --shadowed-spots: N spots and an added directional light cast and move every frame, so each
# timed frame draws all N + 1 maps again (counted by the frame's own stats, not timed); with
# --shadows off the same lights (one more than the count) move and cast nothing.
expect_exit 0 "bench --shadowed-spots 2" -- "$GBR" bench --size 64x36 --lights 16 --shadowed-spots 2 --frames 2 --warmup 1 --strategies deferred-naive,tiled --out "$WORK/ss" --quiet
expect_exit 0 "bench --shadowed-spots 2 --shadows off" -- "$GBR" bench --size 64x36 --lights 16 --shadowed-spots 2 --shadows off --frames 2 --warmup 1 --strategies deferred-naive --out "$WORK/ss-off" --quiet
python3 - "$WORK/ss" "$WORK/ss-off" <<'PY' && pass "shadowed spots: 3 maps drawn per frame, ms per map reported; none with --shadows off" || fail "shadowed spots"
import csv, json, sys
on = json.load(open(sys.argv[1] + "/bench.json"))["rows"]
off = json.load(open(sys.argv[2] + "/bench.json"))["rows"]
assert len(on) == 2 and len(off) == 1, (on, off)
for r in on:
    assert r["lights"] == 17, r
    assert r["shadow_maps_rendered"] == 3, r
    assert r["shadow_ms_per_map"] > 0, r
for r in off:
    assert r["lights"] == 17 and r["shadow_maps_rendered"] == 0 and r["shadow_ms_per_map"] is None, r
    assert "shadow-maps" not in r["pass_ms"] or r["pass_ms"]["shadow-maps"] < 1, r
rows = list(csv.DictReader(open(sys.argv[1] + "/bench.csv")))
assert [float(r["shadow_maps_rendered"]) for r in rows] == [3.0, 3.0], rows
assert all(float(r["shadow_ms_per_map"]) > 0 for r in rows), rows
PY
expect_exit 2 "bad --shadowed-spots" -- "$GBR" bench --shadowed-spots 204 --out "$WORK/d"
expect_exit 2 "bad --shadow-sizes" -- "$GBR" bench --sweep --shadow-sizes 256,1000 --out "$WORK/d"
expect_stderr "--shadow-sizes: '1000' is not a power of two" "the message names the size"
expect_exit 2 "bad --shadow-filters" -- "$GBR" bench --sweep --shadow-filters hard,soft --out "$WORK/d"
expect_exit 2 "bad --cutoffs" -- "$GBR" bench --sweep --cutoffs 0,2 --out "$WORK/d"
expect_exit 2 "bad --layouts" -- "$GBR" bench --sweep --layouts full,tiny --out "$WORK/d"
expect_exit 2 "bad --error-size" -- "$GBR" bench --error --error-size 0x5 --out "$WORK/d"

expect_exit 0 "a tiny budget skips rows" -- "$GBR" bench --size 64x36 --lights 4,4096 --strategies forward --frames 1 --warmup 0 --budget-s 0.000001 --out "$WORK/c"
expect_stdout "skipped: estimated at least" "the skipped row says why, from the row measured before it"
# With nothing measured before it, a row is skipped after its first frame, on that frame's time.
expect_exit 0 "a tiny budget, a first row" -- "$GBR" bench --size 64x36 --lights 4 --strategies forward --frames 2 --warmup 0 --budget-s 0.000001 --out "$WORK/c1"
expect_stdout "skipped after its first frame: .* ms, so 2 frames would take about" "a first row is skipped on its first frame's time"

# --budget-s does not assume a cost linear in the light count (issue 23, item 9: 1 -> 1024
# lights were skipped as "estimated 374 s" when a frame took 0.2 s). The budget here is a
# quarter of what the 1-light row's time, scaled by 1024 lights and 20 frames, would give:
# a linear estimate skips the 1024-light row; the real cost of tiled shading (a fixed part
# and lists that grow far slower than the light count) fits easily, and the row must run.
expect_exit 0 "bench at 1 light" -- "$GBR" bench --size 64x36 --lights 1 --strategies tiled --frames 5 --warmup 1 --out "$WORK/one" --quiet
BUDGET=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["rows"][0]; print("%.3f" % (r["median_ms"] * 1024 * 20 / 4 / 1000))' "$WORK/one/bench.json")
expect_exit 0 "bench 1,1024 lights with --budget-s $BUDGET" -- "$GBR" bench --size 64x36 --lights 1,1024 --strategies tiled --frames 20 --warmup 0 --budget-s "$BUDGET" --out "$WORK/sub"
python3 - "$WORK/sub/bench.json" "$BUDGET" <<'PY' && pass "the 1024-light row runs: its cost is measured, not scaled linearly" || { fail "the 1024-light row"; sed 's/^/  | /' "$WORK/out.txt"; }
import json, sys
rows = {r["lights"]: r for r in json.load(open(sys.argv[1]))["rows"]}
assert not rows[1024]["skipped"], rows[1024]["note"]
assert rows[1024]["median_ms"] * 20 / 1000 <= float(sys.argv[2]), rows[1024]
PY

# --strategies auto: the row renders with what --lighting auto picks, and says what it chose.
expect_exit 0 "bench --strategies auto,tiled" -- "$GBR" bench --size 64x36 --lights 4,256 --strategies auto,tiled --frames 1 --warmup 0 --out "$WORK/auto"
expect_stdout "^auto=(forward|deferred-naive|volumes|tiled|clustered)/full/0.001 " "the table names auto's choice"
python3 - "$WORK/auto/bench.json" <<'PY' && pass "auto rows in bench.json" || fail "auto rows in bench.json"
import json, sys
rows = [r for r in json.load(open(sys.argv[1]))["rows"] if r["strategy"] == "auto"]
assert len(rows) == 2, rows
for r in rows:
    assert not r["skipped"] and r["median_ms"] > 0, r
    assert r["auto_choice"] in ("forward", "deferred-naive", "volumes", "tiled", "clustered"), r
PY
expect_exit 2 "--strategies still refuses an unknown name" -- "$GBR" bench --strategies auto,nope --out "$WORK/d"
expect_stderr "unknown strategy 'nope' \(auto, forward" "the message lists auto too"

# A scene without generators: --lights cannot rescale it; the message says what to do instead.
expect_exit 2 "--lights on a scene without generators" -- "$GBR" bench "$SOURCE_DIR/scenes/point.json" --lights 4,16 --out "$WORK/d"
expect_stderr "point.json: --lights .* has none .*Drop --lights to time the scene with its own lights" "says what to do instead"
expect_exit 0 "the same scene with its own lights" -- "$GBR" bench "$SOURCE_DIR/scenes/point.json" --size 64x36 --frames 1 --warmup 0 --strategies deferred-naive --out "$WORK/own" --quiet

# Min, max and noise (SPEC 9): every row has min_ms <= median <= max_ms, and the rows whose
# max/min exceeds 1.5 are flagged noisy in bench.json, bench.csv and the table. Without warmup
# the first timed frame compiles the row's shaders (3 to 7 ms on llvmpipe, measured, against
# under 1 ms for a later 64x36 frame of this one-cube scene), so its rows are noisy here.
expect_exit 0 "bench without warmup" -- "$GBR" bench "$SOURCE_DIR/scenes/point.json" --size 64x36 --strategies forward,deferred-naive,tiled --frames 3 --warmup 0 --out "$WORK/noise"
expect_stdout "median_ms +min_ms +max_ms +max/min" "the table has min, max and max/min columns"
expect_stdout "NOISY" "a noisy row is flagged in the table"
python3 - "$WORK/noise/bench.json" "$WORK/noise/bench.csv" <<'PY' && pass "noisy rows flagged in bench.json and bench.csv" || fail "noisy flags"
import csv, json, sys
rows = json.load(open(sys.argv[1]))["rows"]
for r in rows:
    assert r["min_ms"] <= r["median_ms"] <= r["max_ms"], r
    assert abs(r["max_over_min"] - r["max_ms"] / r["min_ms"]) < 1e-6, r
    assert r["noisy"] == (r["max_ms"] / r["min_ms"] > 1.5), r
assert any(r["noisy"] for r in rows), [(r["label"], r["max_over_min"]) for r in rows]
table = list(csv.DictReader(open(sys.argv[2])))
assert [int(t["noisy"]) for t in table] == [int(r["noisy"]) for r in rows], table
PY

# The plots (scripts/plot_bench.py), where matplotlib is: min-max bars, plain numbers on the
# log axes, and a Pareto front that is a line even when one point makes it (the showcase's
# sweep: every row has the same error).
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    /usr/bin/python3 - "$SOURCE_DIR/scripts/plot_bench.py" "$WORK" <<'PY' && pass "plots: bars, plain log labels, the Pareto front drawn" || fail "plots"
import importlib.util, sys
spec = importlib.util.spec_from_file_location("plot_bench", sys.argv[1])
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)
assert [plot.plain(v) for v in (1, 20, 1000, 65536, 0.5, 1e-6)] == ["1", "20", "1000", "65536", "0.5", "1e-6"]
figures = []
plot.save = lambda fig, path: figures.append(fig)
rows = [dict(strategy=s, layout="full", cutoff=c, lights=n, skipped=False, median_ms=m, min_ms=m * 0.9,
             max_ms=m * 1.2, relative_rmse=2e-6)
        for s, k in (("tiled", 1.0), ("forward", 3.0)) for n in (1, 256, 4096) for c in (0, 1e-3)
        for m in [10 * k + n * k / 100 + c]]
plot.plot_lights({"size": "64x36"}, rows, ".")
plot.plot_error({"size": "64x36"}, rows, ".")
lights, error = figures[0].axes[0], figures[1].axes[0]
for ax in (lights, error):
    assert ax.containers, "no min-max bars"
    figures[0].canvas.draw(); figures[1].canvas.draw()
    labels = [t.get_text() for t in ax.get_yticklabels() + ax.get_xticklabels() if t.get_text()]
    assert labels and not any("^" in t or "mathdefault" in t for t in labels), labels
front = [l for l in error.get_lines() if l.get_label() == "Pareto front"]
assert front and len(set(front[0].get_xdata())) >= 2, "the Pareto front is no line"
PY
fi
expect_exit 2 "unknown strategy" -- "$GBR" bench --strategies nope --out "$WORK/d"
expect_exit 2 "bad light count" -- "$GBR" bench --lights 0 --out "$WORK/d"

finish
