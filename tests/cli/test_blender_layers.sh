# Blender, a real client of SPEC 7's layer names: its compositor must list every layer of
# `gbr dump` (and the ids of `gbr reference`). Blender shows a layer only as LAYER.CHANNEL,
# which is why the single-channel layers are `material.X`, `object.X`, ... (before they were
# bare `material`, `object`, ..., and Blender 3.4 listed none of the four). Needs Blender
# (Debian's `blender` package, ~88 MB: `GBR_BLENDER=1 scripts/install-deps.sh`); skipped
# without it, as in CI (docs/hardening.md). About 4 s per Blender start.
source "$(dirname "$0")/lib.sh" "$@"

BLENDER="${GBR_BLENDER_BIN:-blender}"
if ! command -v "$BLENDER" >/dev/null 2>&1; then
    echo "skipped: blender not installed (GBR_BLENDER=1 scripts/install-deps.sh; docs/hardening.md)"
    exit 77
fi
LIST="$(dirname "$0")/blender_list_layers.py"

# blender_outputs FILE: sets OUTPUTS to the compositor Image node's outputs for FILE.
blender_outputs() {
    "$BLENDER" -b --factory-startup --python "$LIST" -- "$1" >"$WORK/blender.txt" 2>&1
    grep -q "^image type: MULTILAYER$" "$WORK/blender.txt" && pass "Blender opens $(basename "$1") as a multilayer EXR" ||
        { fail "Blender does not open $(basename "$1") as multilayer"; sed 's/^/  | /' "$WORK/blender.txt" | tail -10; }
    OUTPUTS=$(sed -n 's/^outputs: //p' "$WORK/blender.txt")
    echo "Blender's outputs for $(basename "$1"): $OUTPUTS"
}

# expect_layers OUTPUTS LAYER...: each LAYER is one of OUTPUTS (a space-separated list).
expect_layers() {
    local outputs=" $1 "; shift
    for layer in "$@"; do
        [[ "$outputs" == *" $layer "* ]] && pass "Blender lists $layer" || fail "Blender does not list $layer (it lists:$outputs)"
    done
}

# Every layer of a full dump: RGBA is Blender's Combined (and Alpha), Z its Depth.
expect_exit 0 "dump of the showcase" -- "$GBR" dump --quiet --size 64x36 -o "$WORK/dump.exr"
blender_outputs "$WORK/dump.exr"
expect_layers "$OUTPUTS" Combined Alpha Depth albedo N P ambient diffuse specular emission material object primitive lights

# The reference's triangle ids.
expect_exit 0 "reference of the showcase" -- "$GBR" reference --quiet --size 32x18 -o "$WORK/ref.exr"
blender_outputs "$WORK/ref.exr"
expect_layers "$OUTPUTS" Combined Alpha object primitive
finish
