# glTF on the command line (SPEC 1, 3): sample models render and are described by `gbr info`;
# broken files, made here from copies of valid samples, exit 2 with one message naming the
# file and the glTF element. Needs ../shared/gltf-samples (exit 77 = skipped without it).
source "$(dirname "$0")/lib.sh" "$@"

if [[ -z "$GLTF_SAMPLES" || ! -d "$GLTF_SAMPLES" ]]; then
    echo "skipped: glTF sample models not found at '${GLTF_SAMPLES}' (expected ../shared/gltf-samples beside the checkout)"
    exit 77
fi
S="$GLTF_SAMPLES"
SIZE=(--size 96x54)

# --- valid models -------------------------------------------------------------------------
for model in Box DamagedHelmet; do
    expect_exit 0 "render $model.glb" -- "$GBR" render "$S/$model/$model.glb" "${SIZE[@]}" -o "$WORK/$model.png"
    [[ -s "$WORK/$model.png" ]] && pass "$model.png written" || fail "$model.png not written"
done
expect_exit 0 "render a .gltf with external .bin and images" -- \
    "$GBR" render "$S/TwoSidedPlane/TwoSidedPlane.gltf" "${SIZE[@]}" -o "$WORK/plane.png"

expect_exit 0 "info Box.glb" -- "$GBR" info "$S/Box/Box.glb"
expect_stdout "^scene: .*Box\.glb" "info names the file"
expect_stdout "^meshes: 1 \(24 vertices\)" "info lists Box's one mesh"
expect_stdout "^materials: 2$" "info lists Box's material (+ the default)"
expect_exit 0 "info DamagedHelmet.glb" -- "$GBR" info "$S/DamagedHelmet/DamagedHelmet.glb"
expect_stdout "^meshes: 1 " "info lists the helmet's mesh"
expect_stdout "^materials: 2$" "info lists the helmet's material (+ the default)"
expect_stdout "^textures: [1-9]" "info lists the helmet's textures"

# --- broken files -------------------------------------------------------------------------
# expect_bad FILE DESCRIPTION PATTERN: render FILE exits 2 with exactly one error line, which
# starts with FILE (as given) and then matches PATTERN (grep -E): "FILE: ELEMENT: problem".
expect_bad() {
    local file="$1" what="$2" pattern="$3" name
    name="$(basename "$file")"
    expect_exit 2 "$what" -- "$GBR" render "$file" "${SIZE[@]}" -o "$WORK/out.png"
    expect_stderr "error: ${file//./\\.}: .*$pattern" "$what: message names $name and /$pattern/"
    local lines
    lines=$(grep -c "error:" "$WORK/err.txt")
    [[ "$lines" == 1 ]] && pass "$what: one error line" || fail "$what: $lines error lines"
    [[ ! -e "$WORK/out.png" ]] && pass "$what: no output written" || fail "$what: output written"
}
# applied FILE PATTERN: checks that a sed edit of a copy took effect (the samples may change).
applied() { grep -qE -- "$2" "$1" || fail "edit of $(basename "$1") did not apply (/$2/)"; }

size=$(stat -c %s "$S/Box/Box.glb")
head -c $((size / 2)) "$S/Box/Box.glb" > "$WORK/cut.glb"
expect_bad "$WORK/cut.glb" "truncated GLB" "GLB header: .*truncated"
head -c 10 "$S/Box/Box.glb" > "$WORK/tiny.glb"
expect_bad "$WORK/tiny.glb" "GLB shorter than its header" "GLB header"

cp "$S/Box/Box.glb" "$WORK/magic.glb"
printf 'glTX' | dd of="$WORK/magic.glb" bs=1 seek=0 conv=notrunc status=none
expect_bad "$WORK/magic.glb" "corrupt GLB magic" "GLB header: .*magic"

# JSON: a copy of Triangle.gltf whose "scene" line loses its value (line 2).
mkdir -p "$WORK/json"
cp "$S/Triangle/Triangle.gltf" "$S/Triangle/"*.bin "$WORK/json/"
sed -i 's/"scene" *: *0/"scene" : /' "$WORK/json/Triangle.gltf"
applied "$WORK/json/Triangle.gltf" '"scene" : ,'
expect_bad "$WORK/json/Triangle.gltf" "invalid JSON" "JSON: .*line 2"

# A .gltf whose .bin is not beside it.
mkdir -p "$WORK/nobin"
cp "$S/Cameras/Cameras.gltf" "$WORK/nobin/"
expect_bad "$WORK/nobin/Cameras.gltf" "missing .bin" "buffers\[0\]: .*simpleSquare\.bin"

# Copies of Cameras.gltf with its .bin, each with one edit.
edited() {  # edited NAME: a fresh copy in $WORK/NAME/, path printed
    mkdir -p "$WORK/$1"
    cp "$S/Cameras/Cameras.gltf" "$S/Cameras/simpleSquare.bin" "$WORK/$1/"
    echo "$WORK/$1/Cameras.gltf"
}
f=$(edited unedited)
expect_exit 0 "the unedited copy renders" -- "$GBR" render "$f" "${SIZE[@]}" -o "$WORK/unedited.png"

f=$(edited draco)
sed -i 's/"asset" *: *{/"extensionsUsed" : [ "KHR_draco_mesh_compression" ],\n  "extensionsRequired" : [ "KHR_draco_mesh_compression" ],\n  &/' "$f"
applied "$f" '"extensionsRequired" : \[ "KHR_draco_mesh_compression" \]'
expect_bad "$f" "Draco in extensionsRequired" "extensionsRequired.*KHR_draco_mesh_compression"

# POSITION refers to accessor 7 of 2.
f=$(edited noaccessor)
sed -i 's/"POSITION" *: *1/"POSITION" : 7/' "$f"
applied "$f" '"POSITION" : 7'
expect_bad "$f" "attribute names a missing accessor" "meshes\[0\]\.primitives\[0\].*(accessors\[7\]|accessor 7)"

# The POSITION accessor claims 40 vertices; its buffer view holds 4.
f=$(edited count)
sed -i 's/"count" *: *4,/"count" : 40,/' "$f"
applied "$f" '"count" : 40,'
expect_bad "$f" "accessor count beyond its buffer view" "meshes\[0\]\.primitives\[0\].*accessors\[1\].*bufferViews\[1\]"

# The second index (u16 at byte 2 of the .bin) becomes 9; the square has 4 vertices.
f=$(edited index)
printf '\x09' | dd of="$WORK/index/simpleSquare.bin" bs=1 seek=2 conv=notrunc status=none
expect_bad "$f" "index out of range" "meshes\[0\]\.primitives\[0\].*accessors\[0\].*index 9"

finish
