# What a user reads when something is wrong: option-parser errors in the form
# "gbr: error: ..." with plain wording, --quiet with --verbose refused, scene problems all at
# once, the energy rule's terms and defaults, a warning for a scene without light, Draco
# named, and --help listing every command.
source "$(dirname "$0")/lib.sh" "$@"

# expect_usage DESCRIPTION PATTERN -- ARGS...: exit 2 with one line "gbr: error: PATTERN",
# none of CLI11's own phrasings, and a pointer to the right --help.
expect_usage() {
    local what="$1" pattern="$2"; shift 3
    expect_exit 2 "$what" -- "$GBR" "$@"
    expect_stderr "^gbr: error: $pattern" "$what: plain message"
    if grep -qE "At Most|required but received|Run with --help|The following argument|Could not convert|not in \{" "$WORK/err.txt"; then
        fail "$what: CLI11 wording left: $(cat "$WORK/err.txt")"; else pass "$what: no CLI11 wording"; fi
    [[ $(wc -l < "$WORK/err.txt") == 1 ]] && pass "$what: one line" || fail "$what: $(wc -l < "$WORK/err.txt") lines"
}
printf '{ "format": "gbr-scene/1", "camera": { "fov": 60 } }' > "$WORK/fov.json"
printf '{ "format": "gbr-scene/1", "objects": [ { "mesh": "Sphere" } ] }' > "$WORK/Sphere.json"
expect_usage "option given twice" "--output: given 2 times; give it once \(see gbr render --help\)" -- render -o a.png -o b.png
expect_usage "option without its value" "--size: needs a value after it" -- render --size
expect_usage "number expected" "--cutoff: expected a number, got 'abc'" -- render --cutoff abc
expect_usage "--cutoff nan" "--cutoff: must be a finite number >= 0, got nan" -- render --cutoff nan -o "$WORK/nan.png"
expect_usage "--cutoff -1" "--cutoff: must be a finite number >= 0, got -1" -- render --cutoff -1 -o "$WORK/nan.png"
expect_usage "--cutoff inf (reference)" "--cutoff: must be a finite number >= 0, got inf" -- reference --cutoff inf -o "$WORK/nan.exr"
expect_usage "misspelt key" ".*camera\.fov: unknown key \(did you mean 'fov_y_deg'\?\)" -- render "$WORK/fov.json" -o "$WORK/fov.png"
expect_usage "capitalised primitive" ".*objects\[0\]\.mesh: unknown primitive 'Sphere' \(did you mean 'sphere'\? expected" -- render "$WORK/Sphere.json" -o "$WORK/fov.png"
expect_usage "integer expected" "--threads: expected an integer, got 'x' \(see gbr reference --help\)" -- reference --threads x
expect_usage "value not among the choices" "--backend: 'vulkan' is not one of auto, egl, osmesa" -- render --backend vulkan
expect_usage "unknown strategy" "--lighting: 'volume' is not one of auto, forward, deferred-naive, volumes, tiled, clustered" -- render --lighting volume
expect_usage "unknown option" "unknown option '--no-such-option'" -- render --no-such-option
expect_usage "second scene" "unexpected argument 'two.json'" -- render one.json two.json
expect_usage "missing required option" "missing option --output \(see gbr dump --help\)" -- dump
expect_usage "missing argument" "missing argument B \(see gbr diff --help\)" -- diff a.exr
expect_usage "no command" "no command given \(see gbr --help\)" --
expect_usage "option before the command" "unknown option '--frob' before the command" -- --frob
expect_usage "switch with a value" "--explain: expected nothing \(it is a switch\) or true/false, got 'maybe'" -- render --explain=maybe
expect_usage "--quiet with --verbose" "--quiet and --verbose cannot be used together" -- render -q -v -o "$WORK/qv.png"
[[ ! -e "$WORK/qv.png" ]] && pass "--quiet --verbose renders nothing" || fail "--quiet --verbose rendered"
expect_usage "--verbose with --quiet (info)" "--quiet and --verbose cannot be used together|--verbose and --quiet cannot be used together" -- info --verbose --quiet

# Scene validation: every problem in one run, one line each, in file order.
cat > "$WORK/many.json" <<'JSON'
{ "format": "gbr-scene/1",
  "image": { "width": -5 },
  "materials": { "m": { "k_diffuse": 2 } },
  "lights": [ { "type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0] }, { "type": "laser" } ],
  "objects": [ { "mesh": "teapot" } ] }
JSON
expect_exit 2 "a scene with five mistakes" -- "$GBR" render "$WORK/many.json" -o "$WORK/x.png"
[[ $(grep -c "^gbr: error: $WORK/many.json: " "$WORK/err.txt") == 5 ]] && pass "five error lines, each naming the file" ||
    { fail "expected 5 error lines"; sed 's/^/  | /' "$WORK/err.txt"; }
for place in "image\.width" "materials\.m\.k_diffuse" "lights\[0\]\.attenuation" "lights\[1\]\.type" "objects\[0\]\.mesh"; do
    expect_stderr "many\.json: $place: " "reports $place"
done

# The energy rule names the values and which were defaults.
printf '{ "format": "gbr-scene/1", "ambient": [0.1, 0.1, 0.1], "materials": { "shiny": { "k_specular": 0.4 } } }' > "$WORK/energy.json"
expect_exit 2 "energy rule" -- "$GBR" render "$WORK/energy.json" -o "$WORK/x.png"
expect_stderr "materials\.shiny: k_ambient 0\.1 \(default\) \+ k_diffuse 0\.6 \(default\) \+ k_specular 0\.4 = 1\.1 > 1" "energy terms and defaults named"
expect_exit 0 "energy rule lifted" -- "$GBR" render "$WORK/energy.json" --allow-energy-gain --size 16x16 -o "$WORK/x.png"
expect_stderr "^gbr: warning: .*k_specular 0\.4 = 1\.1 > 1.*allowed by --allow-energy-gain" "lifted: a warning"

# No lights and no ambient: warned (not with --quiet); either one alone: no warning.
printf '{ "format": "gbr-scene/1", "objects": [ { "mesh": "cube" } ] }' > "$WORK/dark.json"
expect_exit 0 "a scene without light" -- "$GBR" render "$WORK/dark.json" --size 16x16 -o "$WORK/dark.png"
expect_stderr "^gbr: warning: $WORK/dark\.json: the scene has no lights and no ambient" "no-light warning"
expect_exit 0 "--quiet" -- "$GBR" render "$WORK/dark.json" --size 16x16 -q -o "$WORK/dark.png"
[[ ! -s "$WORK/err.txt" ]] && pass "--quiet silences it" || fail "--quiet printed: $(cat "$WORK/err.txt")"
expect_exit 0 "showcase" -- "$GBR" render --size 16x16 -o "$WORK/lit.png"
if grep -q "no lights" "$WORK/err.txt"; then fail "warning on a lit scene"; else pass "no warning on a lit scene"; fi

# A Draco-compressed glTF, as an encoder writes it (accessors without bufferView): named.
cat > "$WORK/draco.gltf" <<'JSON'
{ "asset": { "version": "2.0" },
  "extensionsUsed": [ "KHR_draco_mesh_compression" ],
  "extensionsRequired": [ "KHR_draco_mesh_compression" ],
  "buffers": [ { "byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA==" } ],
  "bufferViews": [ { "buffer": 0, "byteLength": 4 } ],
  "accessors": [ { "componentType": 5126, "count": 3, "type": "VEC3" }, { "componentType": 5123, "count": 3, "type": "SCALAR" } ],
  "meshes": [ { "primitives": [ { "attributes": { "POSITION": 0 }, "indices": 1,
      "extensions": { "KHR_draco_mesh_compression": { "bufferView": 0, "attributes": { "POSITION": 0 } } } } ] } ],
  "nodes": [ { "mesh": 0 } ], "scenes": [ { "nodes": [ 0 ] } ], "scene": 0 }
JSON
expect_exit 2 "Draco glTF" -- "$GBR" render "$WORK/draco.gltf" --size 16x16 -o "$WORK/x.png"
expect_stderr "^gbr: error: $WORK/draco\.gltf: extensionsRequired: unsupported extension KHR_draco_mesh_compression \(.*no Draco decoder\)" "Draco named"
if grep -q "invalid bufferView" "$WORK/err.txt"; then fail "tinygltf's accessor message leaked"; else pass "no accessor message"; fi

# --help lists every command of SPEC 1.
"$GBR" --help > "$WORK/help.txt"
for command in render dump reference diff info bench view; do
    grep -qE "^  $command " "$WORK/help.txt" && pass "--help lists $command" || fail "--help does not list $command"
done
finish
