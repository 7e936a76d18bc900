#!/usr/bin/env bash
# gbr render / dump --frames (SPEC 13, docs/cli.md "Frame sequences"): frame k is a pure
# function of the scene and k (frames of one run are byte-identical to the same frames rendered
# alone, in another order or as a subset); complete outputs are skipped, --overwrite renders
# them again, an incomplete one is rendered again; bad ranges and patterns exit 2; the
# animation moves the lights (frame 1 differs from frame 0, and frame 0 from the still image,
# since a light starts its orbit `radius` from its position); a radius-0 orbit and a scene
# without animation give the still image in every frame. Compared with cmp: the same bytes, not
# a tolerance, since nothing but the light positions may change between two frames.
source "$(dirname "$0")/lib.sh" "$@"

scene() {  # scene NAME ANIMATION_JSON: a floor, a sphere, two point lights and a spot
    cat >"$WORK/$1.json" <<EOF
{ "format": "gbr-scene/1",
  "image": { "width": 48, "height": 27 },
  "camera": { "position": [0, 3, 5], "target": [0, 0, 0] },
  $2
  "lights": [
    { "type": "point", "position": [-1, 1, 0], "intensity": [2, 1, 1], "attenuation": [1, 0, 1] },
    { "type": "point", "position": [1, 0.5, 1], "intensity": [1, 2, 1], "attenuation": [1, 0, 1] },
    { "type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff_deg": 40 },
    { "type": "directional", "direction": [0, -1, -1], "intensity": [0.1, 0.1, 0.1] } ],
  "objects": [ { "mesh": "plane", "scale": [6, 1, 6] }, { "mesh": "sphere", "translate": [0, 0.5, 0] } ] }
EOF
}
scene anim '"animation": { "light_orbits": { "radius": 0.75, "period_s": 2, "seed": 3 } },'
scene still ''
scene zero '"animation": { "light_orbits": { "radius": 0, "period_s": 2, "seed": 3 } },'
R=("$GBR" render --backend auto)

# One run of six frames, then frames 3 and 1 alone, then 4:0 is refused but 1:5:2 is a subset.
mkdir -p "$WORK/run" "$WORK/one" "$WORK/sub"
expect_exit 0 "render --frames 0:5 in one run" -- "${R[@]}" "$WORK/anim.json" --frames 0:5 -o "$WORK/run/f.####.exr"
expect_stderr "frame 5 \(6 of 6\): wrote .*/f\.0005\.exr" "one progress line per frame"
[[ $(grep -c "): wrote " "$WORK/err.txt") == 6 ]] && pass "six frames written" || fail "six frames written"
expect_exit 0 "frame 3 alone" -- "${R[@]}" "$WORK/anim.json" --frames 3 -o "$WORK/one/f.####.exr"
expect_exit 0 "frame 1 alone (1:1)" -- "${R[@]}" "$WORK/anim.json" --frames 1:1 -o "$WORK/one/f.####.exr"
expect_exit 0 "frames 1:5:2" -- "${R[@]}" "$WORK/anim.json" --frames 1:5:2 -o "$WORK/sub/f.####.exr"
for k in 3 1; do
    cmp -s "$WORK/run/f.000$k.exr" "$WORK/one/f.000$k.exr" && pass "frame $k alone = frame $k of the run (bytes)" ||
        fail "frame $k alone differs from frame $k of the run"
done
for k in 1 3 5; do
    cmp -s "$WORK/run/f.000$k.exr" "$WORK/sub/f.000$k.exr" && pass "frame $k of 1:5:2 = frame $k of 0:5 (bytes)" ||
        fail "frame $k of 1:5:2 differs"
done
[[ ! -e "$WORK/sub/f.0002.exr" && ! -e "$WORK/sub/f.0000.exr" ]] && pass "STEP 2 skips frames 2 and 4" || fail "STEP"
ls -A "$WORK/run" | grep -q tmp && fail "a temporary file is left in the output folder" || pass "no temporary left"

# The animation moves the lights; frame 0 is not the still image (each light starts on its
# orbit at its own phase, radius from its position); radius 0 keeps every frame the still.
cmp -s "$WORK/run/f.0000.exr" "$WORK/run/f.0001.exr" && fail "frame 1 = frame 0: the lights did not move" ||
    pass "frame 1 differs from frame 0"
expect_exit 0 "the still image (no --frames)" -- "${R[@]}" "$WORK/anim.json" -o "$WORK/still.exr"
cmp -s "$WORK/still.exr" "$WORK/run/f.0000.exr" && fail "frame 0 = the still image" ||
    pass "frame 0 differs from the still (the orbit starts radius from the light)"
expect_exit 0 "radius 0, frames 0:2" -- "${R[@]}" "$WORK/zero.json" --frames 0:2 -o "$WORK/zero.#.exr"
for k in 0 2; do
    cmp -s "$WORK/still.exr" "$WORK/zero.$k.exr" && pass "radius 0: frame $k = the still image (bytes)" ||
        fail "radius 0: frame $k differs from the still image"
done

# A scene without animation: every frame the still image, one warning for the run.
expect_exit 0 "no animation, frames 0:1" -- "${R[@]}" "$WORK/still.json" --frames 0:1 -o "$WORK/static.##.exr"
expect_stderr "no animation.light_orbits: every frame is the same image" "warned: no animation"
[[ $(grep -c "no animation" "$WORK/err.txt") == 1 ]] && pass "one warning" || fail "one warning"
cmp -s "$WORK/static.00.exr" "$WORK/static.01.exr" && cmp -s "$WORK/static.01.exr" "$WORK/still.exr" &&
    pass "no animation: frames equal the still image" || fail "no animation: frames differ"

# Resume: complete outputs are skipped and untouched; --overwrite renders them again (the same
# bytes); a truncated one and a missing one are rendered again; a leftover temporary is not an output.
cp -a "$WORK/run" "$WORK/before"
touch -d '2001-01-01' "$WORK/run/"*.exr
expect_exit 0 "rerun over complete frames" -- "${R[@]}" "$WORK/anim.json" --frames 0:5 -o "$WORK/run/f.####.exr"
[[ $(grep -c "already complete, skipped" "$WORK/err.txt") == 6 ]] && pass "six frames skipped, said so" ||
    fail "skipped frames not reported"
[[ -z "$(find "$WORK/run" -newermt '2001-01-02' -name '*.exr')" ]] && pass "skipped outputs untouched" || fail "rewritten"
expect_exit 0 "--overwrite" -- "${R[@]}" "$WORK/anim.json" --frames 0:5 --overwrite -o "$WORK/run/f.####.exr"
[[ $(grep -c "): wrote " "$WORK/err.txt") == 6 ]] && pass "--overwrite renders all six again" || fail "--overwrite"
head -c 300 "$WORK/before/f.0002.exr" >"$WORK/run/f.0002.exr"
rm "$WORK/run/f.0004.exr"
head -c 300 "$WORK/before/f.0004.exr" >"$WORK/run/.f.0004.exr.tmp-dead01"
expect_exit 0 "resume after a truncated and a missing frame" -- "${R[@]}" "$WORK/anim.json" --frames 0:5 -o "$WORK/run/f.####.exr"
expect_stderr "f\.0002\.exr.*rendering frame 2 again" "the truncated frame is named and rendered again"
[[ $(grep -c "): wrote " "$WORK/err.txt") == 2 ]] && pass "exactly frames 2 and 4 rendered" || fail "resume rendered the wrong frames"
for k in 0 1 2 3 4 5; do
    cmp -s "$WORK/before/f.000$k.exr" "$WORK/run/f.000$k.exr" || fail "frame $k changed across reruns"
done
pass "every frame the same bytes after resume and --overwrite"
mkdir -p "$WORK/small"
"${R[@]}" "$WORK/anim.json" --size 24x14 -o "$WORK/small/f.0001.png" --quiet
expect_exit 0 "a frame of the wrong size is not complete" -- "${R[@]}" "$WORK/anim.json" --frames 1 -o "$WORK/small/f.####.png"
expect_stderr "24x14, not the frame's 48x27" "the size mismatch is said"

# PNG frames and dump frames.
expect_exit 0 "PNG frames" -- "${R[@]}" "$WORK/anim.json" --frames 2:3 -o "$WORK/p.###.png" --quiet
[[ -s "$WORK/p.002.png" && -s "$WORK/p.003.png" && ! -s "$WORK/err.txt" ]] && pass "PNG frames, --quiet silent" || fail "PNG frames"
expect_exit 0 "dump --frames 0:1" -- "$GBR" dump "$WORK/anim.json" --frames 0:1 -o "$WORK/d.#.exr" --layers RGBA,lights
expect_exit 0 "dump frame 1 alone" -- "$GBR" dump "$WORK/anim.json" --frames 1 -o "$WORK/d1.#.exr" --layers RGBA,lights
cmp -s "$WORK/d.1.exr" "$WORK/d1.1.exr" && pass "dump frame 1 alone = frame 1 of the run" || fail "dump frame 1 differs"
expect_exit 0 "dump rerun skips" -- "$GBR" dump "$WORK/anim.json" --frames 0:1 -o "$WORK/d.#.exr" --layers RGBA,lights
[[ $(grep -c "already complete, skipped" "$WORK/err.txt") == 2 ]] && pass "dump frames skipped" || fail "dump skip"

# Usage errors: exit 2, with the option and what is wrong.
for bad in "5:3|comes before the first" "0:5:0|STEP must be at least 1" "abc|'abc' is not a whole number" \
           "1:2:3:4|expected A:B" "-1:3|is not a whole number" "1.5:3|'1.5' is not" "0:|'' is not" \
           "0:99999999|not a whole number in 0..9999999"; do
    range="${bad%%|*}"
    expect_exit 2 "--frames $range" -- "${R[@]}" "$WORK/anim.json" --frames="$range" -o "$WORK/bad.####.png"
    expect_stderr "--frames $range: .*${bad#*|}" "--frames $range: the message says why"
done
expect_exit 2 "an output without #" -- "${R[@]}" "$WORK/anim.json" --frames 0:1 -o "$WORK/bad.png"
expect_stderr "needs an output pattern with a run of #" "no #: the message says so"
expect_exit 2 "two runs of #" -- "${R[@]}" "$WORK/anim.json" --frames 0:1 -o "$WORK/b##d.##.png"
expect_exit 2 "--stats with --frames" -- "${R[@]}" "$WORK/anim.json" --frames 0:1 -o "$WORK/b.#.png" --stats "$WORK/s.json"
expect_exit 2 "--fps 0" -- "${R[@]}" "$WORK/anim.json" --frames 0:1 --fps 0 -o "$WORK/b.#.png"
expect_exit 2 "dump --frames without #" -- "$GBR" dump "$WORK/anim.json" --frames 0:1 -o "$WORK/d.exr"
ls "$WORK"/bad* "$WORK"/b.* 2>/dev/null | grep -q . && fail "a refused run wrote something" || pass "refused runs wrote nothing"

finish
