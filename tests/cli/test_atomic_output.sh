# SPEC 1: nothing is ever half-written; a failed run leaves an existing output untouched and
# no temporary file behind.
source "$(dirname "$0")/lib.sh" "$@"

printf 'precious' > "$WORK/out.png"
printf '{ "format": "gbr-scene/1", "image": { "width": -5 } }' > "$WORK/bad.json"
expect_exit 2 "invalid scene" -- "$GBR" render "$WORK/bad.json" -o "$WORK/out.png"
[[ "$(cat "$WORK/out.png")" == precious ]] && pass "output untouched after exit 2" || fail "output changed after exit 2"

expect_exit 3 "no GL context" -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json \
    "$GBR" render --backend egl --size 16x16 -o "$WORK/out.png"
[[ "$(cat "$WORK/out.png")" == precious ]] && pass "output untouched after exit 3" || fail "output changed after exit 3"

mkdir -p "$WORK/dir.exr"
expect_exit 1 "output path is a directory" -- "$GBR" render --size 16x16 -o "$WORK/dir.exr"
leftovers=$(find "$WORK" -name '*.tmp*' | wc -l)
[[ "$leftovers" == 0 ]] && pass "no temporary files left" || fail "$leftovers temporary files left"

expect_exit 0 "replacing an existing output" -- "$GBR" render --size 16x16 -o "$WORK/out.png"
[[ "$(head -c 4 "$WORK/out.png" | tail -c 3)" == PNG ]] && pass "output replaced by a PNG" || fail "output not replaced"
finish
