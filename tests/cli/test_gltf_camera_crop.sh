# A glTF camera that crops the model (issue 23, item 3): one warning naming the camera and
# suggesting --camera auto, on render and info (every command that loads the scene); none for a camera that shows the whole
# model, for --camera auto, or with --quiet. The files come from tests/cli/make_gltf.py: a cube on
# a 6 x 6 plane, its camera 1.8 m from the cube (crops the plane) or 12 m away (shows it all).
source "$(dirname "$0")/lib.sh" "$@"
HERE="$(dirname "$0")"
SIZE=(--size 160x90)
python3 "$HERE/make_gltf.py" "$WORK/close.gltf" --camera 0.5,1.2,1.6 || fail "make close.gltf"
python3 "$HERE/make_gltf.py" "$WORK/far.gltf" --camera 6,5,9 || fail "make far.gltf"

crop_lines() { grep -c "crops the model" "$WORK/err.txt"; }

expect_exit 0 "render with a cropping file camera" -- "$GBR" render "$WORK/close.gltf" "${SIZE[@]}" -o "$WORK/a.png"
expect_stderr "warning: .*close\.gltf: cameras\[0\] 'file-camera' crops the model: [0-9.]+% of its vertices lie outside the 160x90 image; --camera auto frames all of it" \
    "the warning names the file, the camera and the image, and suggests --camera auto"
[[ "$(crop_lines)" == 1 ]] && pass "one crop warning" || fail "$(crop_lines) crop warnings"

expect_exit 0 "render the cropping camera chosen by index" -- "$GBR" render "$WORK/close.gltf" "${SIZE[@]}" -o "$WORK/a.png" --camera 0
[[ "$(crop_lines)" == 1 ]] && pass "--camera 0: one crop warning" || fail "--camera 0: $(crop_lines) crop warnings"

expect_exit 0 "--camera auto on the same file" -- "$GBR" render "$WORK/close.gltf" "${SIZE[@]}" -o "$WORK/b.png" --camera auto
[[ "$(crop_lines)" == 0 ]] && pass "--camera auto: no crop warning" || fail "--camera auto still warns"

expect_exit 0 "a file camera that shows the whole model" -- "$GBR" render "$WORK/far.gltf" "${SIZE[@]}" -o "$WORK/c.png"
[[ "$(crop_lines)" == 0 ]] && pass "a whole view: no crop warning" || fail "a whole view warns"

expect_exit 0 "--quiet" -- "$GBR" render "$WORK/close.gltf" "${SIZE[@]}" -o "$WORK/a.png" --quiet
[[ ! -s "$WORK/err.txt" ]] && pass "--quiet: nothing on stderr" || fail "--quiet printed something"

expect_exit 0 "info with the cropping camera" -- "$GBR" info "$WORK/close.gltf"
[[ "$(crop_lines)" == 1 ]] && pass "info: one crop warning (at the file camera's 960x540)" || fail "info: $(crop_lines) crop warnings"

# The shared Cameras sample's two cameras show its square whole: no warning.
if [[ -n "$GLTF_SAMPLES" && -f "$GLTF_SAMPLES/Cameras/Cameras.gltf" ]]; then
    for c in 0 1; do
        expect_exit 0 "Cameras.gltf --camera $c" -- "$GBR" render "$GLTF_SAMPLES/Cameras/Cameras.gltf" "${SIZE[@]}" -o "$WORK/d.png" --camera $c
        [[ "$(crop_lines)" == 0 ]] && pass "Cameras.gltf camera $c: no crop warning" || fail "Cameras.gltf camera $c warns"
    done
fi

finish
