# The shadow options of SPEC 1 and 4.5 on the command line (docs/shadows.md): the scene key's
# errors, --shadows and --shadow-budget, the GL shadow-map pass and --explain's shadows line,
# the dump's and gbr reference's shadowed.X and --layers.
source "$(dirname "$0")/lib.sh" "$@"

SIZE=(--size 64x36)
# A floor, a cube above it and a spot over the cube that casts a shadow (light 1); light 0 does not.
cat >"$WORK/shadow.json" <<'JSON'
{ "format": "gbr-scene/1",
  "camera": { "position": [0, 4, 4], "target": [0, 0, 0] },
  "lights": [ { "type": "directional", "direction": [0, -1, -0.2], "intensity": [0.2, 0.2, 0.2] },
              { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "shadow": { "map_size": 1024 } } ],
  "objects": [ { "mesh": "plane", "scale": [6, 1, 6] },
               { "mesh": "cube", "translate": [0, 1, 0], "scale": [0.6, 0.1, 0.6] } ] }
JSON
sed 's/, *"shadow": { "map_size": 1024 }//' "$WORK/shadow.json" >"$WORK/plain.json"
grep -q shadow "$WORK/plain.json" && fail "plain.json still has a shadow key"

expect_exit 0 "render of a scene with a shadowed light" -- "$GBR" render "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/gl.exr"
grep -q "casts a shadow" "$WORK/err.txt" && fail "a GL render of a shadowed light warns" || pass "GL renders shadows: no warning"
expect_exit 0 "dump of a scene with a shadowed light" -- "$GBR" dump "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/dump.exr"
expect_exit 0 "--explain" -- "$GBR" render "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/gl2.exr" --explain --quiet
expect_stdout "^shadows: light 1 casts one, 1 kept with a map" "--explain's shadows line names the light"
expect_stdout "^  light 1: spot, perspective 1024 x 1024, hard" "--explain lists its map"
expect_stdout "run   shadow-maps" "the shadow-map pass runs"
expect_exit 0 "--shadows off" -- "$GBR" render "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/off.exr" --shadows off --explain
expect_stdout "^shadows: no light casts one" "--shadows off: no light casts"
expect_stdout "skip  shadow-maps: no light casts a shadow" "--shadows off: the shadow-map pass is skipped"
# A glTF file without lights gets the default rig, whose key light casts (SPEC 4.5); the rig is
# made when the camera is chosen, and --shadows off must reach it too.
DUCK="$(find "$GLTF_SAMPLES" -name Duck.glb 2>/dev/null | head -1)"
if [[ -n "$DUCK" ]]; then
    expect_exit 0 "the default rig" -- "$GBR" render "$DUCK" "${SIZE[@]}" -o "$WORK/rig.exr" --explain
    expect_stdout "run   shadow-maps" "the default rig's key light casts a shadow"
    expect_exit 0 "the default rig, --shadows off" -- "$GBR" render "$DUCK" "${SIZE[@]}" -o "$WORK/rig-off.exr" --shadows off --explain
    expect_stdout "skip  shadow-maps: no light casts a shadow" "--shadows off reaches the default rig's key light"
else
    echo "note: no Duck.glb under '$GLTF_SAMPLES'; the default rig's checks are left out"
fi
expect_exit 0 "--shadows on over a scene without keys" -- "$GBR" render "$WORK/plain.json" "${SIZE[@]}" -o "$WORK/on.exr" --shadows on --explain
expect_stdout "^shadows: lights 0 and 1 cast one, 2 kept with a map" "--shadows on: every light casts"
expect_exit 0 "--shadow-budget 64" -- "$GBR" render "$WORK/plain.json" "${SIZE[@]}" -o "$WORK/b.exr" --shadow-budget 64 --quiet
# 1024 x 1024 and its depth buffer take 8 MB: 4 MB halves it; 0 MB leaves it without a map, named.
expect_exit 0 "--shadow-budget 4" -- "$GBR" render "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/b.exr" --shadow-budget 4 --explain
expect_stderr "warning: light 1 gets a smaller shadow map than asked, to fit --shadow-budget 4 MB" "the budget's warning"
expect_stdout "^  light 1: spot, perspective 512 x 512, hard \(asked 1024: the shadow budget\)" "--explain: the smaller map"
expect_exit 0 "--shadow-budget 0" -- "$GBR" render "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/b.exr" --shadow-budget 0 --explain
expect_stderr "warning: light 1 casts no shadow: its map does not fit --shadow-budget 0 MB" "no map: warned"
expect_stdout "^  light 1: no map \(asked 1024; the shadow budget of 0 MB is spent\)" "--explain names the light without a map"
expect_stdout "skip  shadow-maps: no shadow map fits --shadow-budget 0 MB" "the pass says why it is skipped"
expect_exit 2 "--shadow-budget -1 refused" -- "$GBR" render "$WORK/plain.json" "${SIZE[@]}" -o "$WORK/b.exr" --shadow-budget -1
expect_stderr "must be a whole number of MB in 0..1048576, got .-1." "--shadow-budget -1: the message says the range"
expect_exit 2 "--shadows maybe refused" -- "$GBR" render "$WORK/plain.json" "${SIZE[@]}" -o "$WORK/b.exr" --shadows maybe
# The GL shadow darkens the floor under the cube.
expect_exit 1 "GL: the shadow darkens the image" -- "$GBR" diff "$WORK/gl.exr" "$WORK/off.exr" --max-abs 1e-3

# A bad shadow key: its path and problem, exit 2.
sed 's/"map_size": 1024/"map_size": 1000/' "$WORK/shadow.json" >"$WORK/bad.json"
expect_exit 2 "map_size 1000 refused" -- "$GBR" render "$WORK/bad.json" "${SIZE[@]}" -o "$WORK/b.exr"
expect_stderr "bad.json: lights\[1\]\.shadow\.map_size: must be a power of two" "the message names the path"
sed 's/"map_size": 1024/"map_sise": 1024/' "$WORK/shadow.json" >"$WORK/bad.json"
expect_exit 2 "unknown key in shadow refused" -- "$GBR" info "$WORK/bad.json"
expect_stderr "lights\[1\]\.shadow\.map_sise" "the unknown key's path"

# The reference: exact shadow rays. Its image differs from the unshadowed one where the cube
# shadows the floor, and it carries shadowed.X.
expect_exit 0 "reference, shadowed" -- "$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/ref.exr" --quiet
expect_exit 0 "reference, --shadows off" -- "$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/ref-off.exr" --quiet --shadows off
expect_exit 1 "the shadow darkens the reference" -- "$GBR" diff "$WORK/ref.exr" "$WORK/ref-off.exr" --max-abs 1e-3
expect_exit 0 "reference --layers=all" -- "$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/all.exr" --quiet --layers=all
expect_exit 0 "reference, a bare --layers" -- "$GBR" reference "$WORK/shadow.json" --layers "${SIZE[@]}" -o "$WORK/bare.exr" --quiet
cmp -s "$WORK/bare.exr" "$WORK/all.exr" && pass "a bare --layers is --layers=all" || fail "a bare --layers differs from --layers=all"
expect_exit 0 "reference --layers shadowed,Z" -- "$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/two.exr" --quiet --layers shadowed,Z
expect_exit 2 "reference --layers bogus" -- "$GBR" reference "$WORK/shadow.json" "${SIZE[@]}" -o "$WORK/x.exr" --layers bogus
expect_stderr "--layers: unknown layer 'bogus'" "the unknown layer is named"
if command -v exrheader >/dev/null 2>&1; then
    channels() { exrheader "$1" | sed -n 's/^ \+\([A-Za-z.]*\), \+32-bit floating-point.*/\1/p' | tr '\n' ' '; }
    got="$(channels "$WORK/ref.exr")"
    [[ "$got" == "A B G R ambient.B ambient.G ambient.R diffuse.B diffuse.G diffuse.R emission.B emission.G emission.R object.X primitive.X shadowed.X specular.B specular.G specular.R " ]] &&
        pass "the default reference output adds shadowed.X" || fail "default reference channels: $got"
    got="$(channels "$WORK/dump.exr")"
    [[ " $got" == *" shadowed.X "* ]] && pass "the GL dump writes shadowed.X" || fail "dump channels: $got"
    got="$(channels "$WORK/ref-off.exr")"
    [[ "$got" != *shadowed* ]] && pass "no shadowed.X without a shadow-casting light" || fail "--shadows off channels: $got"
    got="$(channels "$WORK/all.exr")"
    for ch in N.X P.Z Z material.X object.X primitive.X shadowed.X diffuse.R; do
        [[ " $got" == *" $ch "* ]] && pass "--layers=all writes $ch" || fail "--layers=all lacks $ch: $got"
    done
    got="$(channels "$WORK/two.exr")"
    [[ "$got" == "A B G R Z shadowed.X " ]] && pass "--layers shadowed,Z writes those beside RGBA" || fail "--layers shadowed,Z: $got"
else
    echo "exrheader not installed: the channel lists are not checked (package openexr)"
fi
finish
