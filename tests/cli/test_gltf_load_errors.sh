# glTF load errors all at once (issue 23, item 5): every missing or undecodable image and
# buffer of a .gltf is reported in one run, one "FILE: ELEMENT: problem (tried PATH)" line each,
# before any image is decoded. Copies of the TextureTransformTest sample (one .bin, five images)
# lose three images, then one more is overwritten with text, then the .bin goes too.
# Needs ../shared/gltf-samples (exit 77 = skipped without it).
source "$(dirname "$0")/lib.sh" "$@"
S="$GLTF_SAMPLES/TextureTransformTest"
if [[ -z "$GLTF_SAMPLES" || ! -f "$S/TextureTransformTest.gltf" ]]; then
    echo "skipped: TextureTransformTest not found under '${GLTF_SAMPLES}' (expected ../shared/gltf-samples)"
    exit 77
fi
D="$WORK/tt"
mkdir -p "$D"
cp "$S"/*.gltf "$S"/*.bin "$S"/*.png "$D/"
F="$D/TextureTransformTest.gltf"
expect_exit 0 "the unedited copy renders" -- "$GBR" render "$F" --size 160x90 -o "$WORK/ok.png"

errors() { grep -c "error:" "$WORK/err.txt"; }
rm "$D/UV.png" "$D/Arrow.png" "$D/Correct.png"
expect_exit 2 "three images missing" -- "$GBR" render "$F" --size 160x90 -o "$WORK/a.png"
for pair in "0 UV" "1 Arrow" "2 Correct"; do
    set -- $pair
    expect_stderr "error: ${F//./\\.}: images\[$1\]: image file '$2\.png' is missing \(tried ${D//./\\.}/$2\.png\)" \
        "images[$1] $2.png named with the path tried"
done
[[ "$(errors)" == 3 ]] && pass "three error lines, one run" || fail "$(errors) error lines, expected 3"
[[ ! -e "$WORK/a.png" ]] && pass "no output written" || fail "output written"

printf 'not an image\n' > "$D/Error.png"
expect_exit 2 "three missing and one undecodable" -- "$GBR" render "$F" --size 160x90 -o "$WORK/a.png"
expect_stderr "images\[4\] \('Error\.png'\): cannot decode image \(not PNG or JPEG data\) \(tried ${D//./\\.}/Error\.png\)" \
    "the undecodable image is named with the path tried"
[[ "$(errors)" == 4 ]] && pass "four error lines, one run" || fail "$(errors) error lines, expected 4"

rm "$D/TextureTransformTest.bin"
expect_exit 2 "the buffer missing too" -- "$GBR" render "$F" --size 160x90 -o "$WORK/a.png"
expect_stderr "buffers\[0\]: file 'TextureTransformTest\.bin' not found \(tried ${D//./\\.}/TextureTransformTest\.bin\)" \
    "the missing buffer is named with the path tried"
expect_stderr "images\[2\]: image file 'Correct\.png' is missing" "the missing images are still named"
[[ "$(errors)" == 4 ]] && pass "buffer and three images: four lines (the undecodable one needs the buffer's read)" ||
    fail "$(errors) error lines, expected 4"

expect_exit 2 "info reports them the same way" -- "$GBR" info "$F"
[[ "$(errors)" == 4 ]] && pass "info: four error lines" || fail "info: $(errors) error lines"

finish
