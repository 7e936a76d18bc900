# gbr diff's shadow classification (docs/shadows.md, "gbr diff"): with shadowed.X in both
# files it counts the pixels whose counts differ, in total and outside the edge band around B's
# shadow boundaries, in the text and in --json.
source "$(dirname "$0")/lib.sh" "$@"

SIZE=(--size 160x90)
# Seen from above: a floor and a square slab 1 m over it, under a spot 3 m up that casts
# a shadow (the camera sees the ring of it that the slab does not hide); the same scene without
# the slab shadows nothing (and the floor keeps object 0).
cat >"$WORK/shadow.json" <<'JSON'
{ "format": "gbr-scene/1",
  "camera": { "position": [0, 4, 0.01], "target": [0, 0, 0] },
  "lights": [ { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "shadow": { "map_size": 1024 } } ],
  "objects": [ { "mesh": "plane", "scale": [6, 1, 6] },
               { "mesh": "cube", "translate": [0.3, 1, 0], "scale": [1.2, 0.05, 1.2] } ] }
JSON
python3 - "$WORK/shadow.json" "$WORK/open.json" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["objects"] = scene["objects"][:1]
json.dump(scene, open(sys.argv[2], "w"))
PY
"$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/ref.exr" --quiet || fail "reference"
"$GBR" reference "$WORK/open.json" "${SIZE[@]}" -o "$WORK/open.exr" --quiet || fail "reference without the slab"
"$GBR" dump "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/dump.exr" --quiet || fail "dump"

# field FILE KEY: one number of the "shadow" object of a diff --json.
field() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["shadow"][sys.argv[2]])' "$1" "$2"; }

expect_exit 0 "the reference against itself" -- "$GBR" diff --json "$WORK/ref.exr" "$WORK/ref.exr"
cp "$WORK/out.txt" "$WORK/self.json"
[[ "$(field "$WORK/self.json" misclassified_pixels)" == 0 ]] && pass "itself: no misclassified pixel" || fail "itself: $(cat "$WORK/self.json")"
shadowed="$(field "$WORK/self.json" shadowed_pixels_b)"
((shadowed > 100)) && pass "the slab shadows $shadowed floor pixels" || fail "the slab shadows $shadowed pixels"

# Without the slab nothing is shadowed: exactly B's shadowed pixels are misclassified (those
# the slab hides in B see another triangle and are left out, as from the shading error).
expect_exit 0 "no slab against the reference" -- "$GBR" diff --json "$WORK/open.exr" "$WORK/ref.exr"
cp "$WORK/out.txt" "$WORK/open.json.out"
[[ "$(field "$WORK/open.json.out" misclassified_pixels)" == "$shadowed" ]] &&
    pass "no slab: B's $shadowed shadowed pixels misclassified" || fail "no slab: $(cat "$WORK/open.json.out")"
outside="$(field "$WORK/open.json.out" misclassified_outside_band)"
((outside > 0 && outside < shadowed)) && pass "no slab: $outside of them outside the band (the shadow's interior)" ||
    fail "no slab: $outside outside the band of $shadowed"
expect_exit 0 "--shadow-band 0" -- "$GBR" diff --json --shadow-band 0 "$WORK/open.exr" "$WORK/ref.exr"
[[ "$(field "$WORK/out.txt" misclassified_outside_band)" == "$shadowed" ]] && pass "a band of 0 px leaves every one outside" ||
    fail "--shadow-band 0: $(cat "$WORK/out.txt")"

# GL's shadow map (1024 texels over the spot's 30-degree cone: 3.5 mm at the floor, a
# pixel several cm) against the exact rays: only edge pixels may differ, none outside the band.
expect_exit 0 "GL dump against the reference" -- "$GBR" diff "$WORK/dump.exr" "$WORK/ref.exr"
expect_stdout "^shadow compared pixels: [0-9]+ \(B shadowed [0-9]+\)" "the text names the compared and shadowed pixels"
expect_stdout "^shadow misclassified outside band: 0 \(0%, band 1.5 px\)" "GL: no misclassified pixel outside the band"
expect_stdout "^shadow misclassified pixels: [0-9]+ " "GL: the total"

expect_exit 2 "--shadow-band -1 refused" -- "$GBR" diff --shadow-band -1 "$WORK/dump.exr" "$WORK/ref.exr"
expect_stderr "--shadow-band: must be a number of pixels in 0..256, got -1" "the message says the range"
"$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/off.exr" --quiet --shadows off || fail "reference --shadows off"
expect_exit 0 "a file without shadowed.X" -- "$GBR" diff "$WORK/off.exr" "$WORK/ref.exr"
grep -q shadow "$WORK/out.txt" && fail "no shadow lines without shadowed.X in both" || pass "no shadow lines without shadowed.X in both"
finish
