# --samples, --camera and progress on the command line (SPEC 1, 3).
#  - --samples 1 writes exactly the bytes of a run without --samples (render PNG and EXR, dump,
#    reference); --samples N writes the output size; bad values and a too large image exit 2
#    before any work.
#  - --camera picks a glTF camera by index or name, or the framing camera; unknown ones exit 2
#    naming the choices.
#  - progress shows on a terminal for work longer than a second, never with --quiet, never
#    when stderr is not a terminal.
source "$(dirname "$0")/lib.sh" "$@"

SCENE="$SOURCE_DIR/scenes/accuracy/directional.json"
SMALL=(--size 64x36)

# --- --samples 1 is no --samples ---------------------------------------------------------
same_bytes() {  # same_bytes WHAT FILE_A FILE_B
    if cmp -s "$2" "$3"; then pass "$1: identical bytes"; else fail "$1: files differ"; fi
}
for out in a.png a.exr; do
    expect_exit 0 "render $out" -- "$GBR" render "$SCENE" "${SMALL[@]}" -o "$WORK/plain-$out"
    expect_exit 0 "render $out --samples 1" -- "$GBR" render "$SCENE" "${SMALL[@]}" --samples 1 -o "$WORK/one-$out"
    same_bytes "render $out" "$WORK/plain-$out" "$WORK/one-$out"
done
expect_exit 0 "dump" -- "$GBR" dump "$SCENE" "${SMALL[@]}" -o "$WORK/plain-dump.exr"
expect_exit 0 "dump --samples 1" -- "$GBR" dump "$SCENE" "${SMALL[@]}" --samples 1 -o "$WORK/one-dump.exr"
same_bytes "dump" "$WORK/plain-dump.exr" "$WORK/one-dump.exr"
expect_exit 0 "reference" -- "$GBR" reference "$SCENE" "${SMALL[@]}" -o "$WORK/plain-ref.exr"
expect_exit 0 "reference --samples 1" -- "$GBR" reference "$SCENE" "${SMALL[@]}" --samples 1 -o "$WORK/one-ref.exr"
same_bytes "reference" "$WORK/plain-ref.exr" "$WORK/one-ref.exr"

# --- --samples N writes the output size ----------------------------------------------------
expect_exit 0 "render --samples 3" -- "$GBR" render "$SCENE" "${SMALL[@]}" --samples 3 -v -o "$WORK/s3.exr"
expect_stderr "--samples 3: rendering 192x108, resolved to 64x36" "the note names both sizes"
expect_exit 0 "dump --samples 2" -- "$GBR" dump "$SCENE" "${SMALL[@]}" --samples 2 -o "$WORK/s2-dump.exr"
expect_exit 0 "reference --samples 2" -- "$GBR" reference "$SCENE" "${SMALL[@]}" --samples 2 -o "$WORK/s2-ref.exr"
if command -v exrheader >/dev/null; then
    for f in s3.exr s2-dump.exr s2-ref.exr; do
        if exrheader "$WORK/$f" | grep -q "dataWindow (type box2i): (0 0) - (63 35)"; then
            pass "$f is 64x36"; else fail "$f is not 64x36"; fi
    done
    exrheader "$WORK/s2-dump.exr" | grep -q 'gbr.samples (type string): "2"' &&
        pass "dump header carries gbr.samples" || fail "dump header lacks gbr.samples"
    exrheader "$WORK/s2-ref.exr" | grep -q 'gbr.samples (type string): "2"' &&
        pass "reference header carries gbr.samples" || fail "reference header lacks gbr.samples"
fi

# --- bad --samples -------------------------------------------------------------------------
for cmd in render reference dump; do
    expect_exit 2 "$cmd --samples 0" -- "$GBR" $cmd "$SCENE" "${SMALL[@]}" --samples 0 -o "$WORK/bad-$cmd.exr"
    expect_stderr "^gbr: error: --samples 0: must be in 1\.\.16$" "$cmd: --samples 0 message"
    expect_exit 2 "$cmd --samples 3 beyond the side limit" -- \
        "$GBR" $cmd "$SCENE" --size 8000x100 --samples 3 -o "$WORK/bad-$cmd.exr"
    expect_stderr "^gbr: error: --samples 3: renders 8000x100 at 24000x300, beyond the side limit of 16384; use fewer samples or a smaller --size$" \
        "$cmd: side limit message"
    [[ ! -e "$WORK/bad-$cmd.exr" ]] && pass "$cmd: nothing written" || fail "$cmd: output written"
done
expect_exit 2 "--samples 17" -- "$GBR" render "$SCENE" --samples 17 -o "$WORK/bad.png"
expect_exit 2 "--samples x" -- "$GBR" render "$SCENE" --samples x -o "$WORK/bad.png"
expect_stderr "--samples: expected an integer, got 'x'" "--samples x message"

# --- --camera ------------------------------------------------------------------------------
if [[ -n "$GLTF_SAMPLES" && -d "$GLTF_SAMPLES" ]]; then
    CAMS="$GLTF_SAMPLES/Cameras/Cameras.gltf"
    expect_exit 0 "info Cameras.gltf" -- "$GBR" info "$CAMS"
    expect_stdout "^cameras: cameras\[0\], cameras\[1\]; rendering with cameras\[0\]$" "info lists the cameras"
    expect_exit 0 "info --camera 1" -- "$GBR" info "$CAMS" --camera 1
    expect_stdout "rendering with cameras\[1\]$" "--camera 1 is cameras[1]"
    expect_exit 0 "info --camera auto" -- "$GBR" info "$CAMS" --camera auto
    expect_stdout "rendering with the framing camera \(auto\)$" "--camera auto is the framing camera"
    expect_exit 2 "--camera 5" -- "$GBR" render "$CAMS" --camera 5 -o "$WORK/cam.png"
    expect_stderr "^gbr: error: --camera 5: the scene has no camera with that index; choose one of cameras\[0\], cameras\[1\], auto \(the framing camera\)$" \
        "--camera 5 names the choices"
    expect_exit 2 "--camera by an unknown name" -- "$GBR" reference "$CAMS" --camera front -o "$WORK/cam.exr"
    expect_stderr "no camera of that name" "--camera front message"
    expect_exit 0 "render --camera 1 --samples 2" -- \
        "$GBR" render "$CAMS" --camera 1 --samples 2 -o "$WORK/cam1.png"
    expect_exit 0 "render a glTF without lights, verbose" -- \
        "$GBR" render "$GLTF_SAMPLES/Box/Box.glb" "${SMALL[@]}" -v -o "$WORK/box.png"
    expect_stderr "no KHR_lights_punctual light: the default rig lights the model, directional key" "the rig is said"
    expect_stderr "background: neutral grey 0\.05" "the background is said"
    expect_stderr "no camera: the framing camera" "the framing camera is said"
else
    echo "note: glTF samples not found; the --camera checks are skipped"
fi
expect_exit 0 "scene file: --camera 0" -- "$GBR" info "$SCENE" --camera 0
expect_stdout "rendering with the scene's camera$" "a scene file's camera is 0"
expect_exit 2 "scene file: --camera 1" -- "$GBR" info "$SCENE" --camera 1
expect_stderr "choose one of 0 \(the scene's camera\), auto \(the framing camera\)" "scene file choices"

# --- progress --------------------------------------------------------------------------------
# GBR_PROGRESS_DELAY_S=0 shows the line from the start (the default waits a second, so that
# short work prints nothing, which tests/unit/test_image_io.cpp checks on a fake clock).
export GBR_PROGRESS_DELAY_S=0
RUN=("$GBR" render "$SCENE" "${SMALL[@]}" --samples 2)
expect_exit 0 "a render with stderr not a terminal" -- "${RUN[@]}" -o "$WORK/p.png"
if grep -q "%" "$WORK/err.txt"; then fail "progress printed to a non-terminal"; else pass "no progress when stderr is not a terminal"; fi
if command -v script >/dev/null; then
    # `script` gives the command a pseudo-terminal; its output (stdout and stderr) is the typescript.
    script -qec "${RUN[*]} -o $WORK/p-tty.png" /dev/null > "$WORK/tty.txt" 2>&1
    if grep -qa "render: 100% \[####################\]" "$WORK/tty.txt"; then pass "progress on a terminal"; else
        fail "no progress on a terminal"; tr '\r' '\n' < "$WORK/tty.txt" | sed 's/^/  | /' | head; fi
    for step in "loading the scene" "uploading the scene" "geometry pass" "lighting pass" \
                "resolving 2x2 samples" "writing $WORK/p-tty.png"; do
        grep -qaF "$step, " "$WORK/tty.txt" && pass "progress shows '$step'" || fail "progress lacks '$step'"
    done
    # The estimate comes from work done (issue 23, item 8): the frame's finished passes. Loading
    # and uploading say nothing about the frame's cost, so no line before the first pass has
    # finished may show one (extrapolating from the load step once said "about 13 s left" of a
    # render that ended 1.2 s later); once one shows, it stays within reason: the time so far
    # plus the time left at most 3x the run's time, + 0.5 s for a loaded machine.
    cat > "$WORK/progress_check.py" <<'PY'
import re, sys
lines = [l for l in re.split(r"[\r\n]", open(sys.argv[1], errors="replace").read()) if l.startswith("render: ")]
seconds = lambda t: float(t.split()[0]) * (60 if "min" in t else 1)
stages = [re.match(r"render: \d+% \[[# ]*\] (?:(.*?), )?([0-9.]+ s)", l) for l in lines]
end = seconds(stages[-1].group(2))
first_pass = next(i for i, m in enumerate(stages) if m.group(1) and m.group(1).endswith(" pass"))
later = next((i for i in range(first_pass, len(stages)) if stages[i].group(1) != stages[first_pass].group(1)), len(stages))
early = [l for l in lines[:later] if " left" in l]
assert not early, "an estimate before any pass finished: %s" % early
for l, m in zip(lines, stages):
    left = re.search(r"about (.*) left", l)
    if left:
        assert seconds(m.group(2)) + seconds(left.group(1)) <= 3 * end + 0.5, (l, end)
print("%d progress lines, the first pass at line %d, %d with an estimate, %.1f s in all" %
      (len(lines), first_pass + 1, sum(" left" in l for l in lines), end))
PY
    python3 "$WORK/progress_check.py" "$WORK/tty.txt" && pass "no estimate before a pass has finished; estimates within reason" ||
        { fail "progress estimates"; tr '\r' '\n' < "$WORK/tty.txt" | sed 's/^/  | /' | head -30; }
    # A model whose load is most of its time (DamagedHelmet: 2048x2048 textures to decode and
    # upload, about 1 s, then about 0.1 s of passes at 480x270): the estimate made from the
    # load step said "about 4.2 s left" at 0.7 s of a 1.3 s run.
    HELMET="$GLTF_SAMPLES/DamagedHelmet/DamagedHelmet.glb"
    if [[ -n "$GLTF_SAMPLES" && -f "$HELMET" ]]; then
        script -qec "$GBR render $HELMET --size 480x270 -o $WORK/helmet.png" /dev/null > "$WORK/tty-helmet.txt" 2>&1
        python3 "$WORK/progress_check.py" "$WORK/tty-helmet.txt" && pass "a slow load gives no estimate until a pass has finished" ||
            { fail "progress estimates of a slow load"; tr '\r' '\n' < "$WORK/tty-helmet.txt" | sed 's/^/  | /' | head -30; }
    fi
    script -qec "${RUN[*]} --quiet -o $WORK/p-q.png" /dev/null > "$WORK/tty-q.txt" 2>&1
    if grep -qa "%" "$WORK/tty-q.txt"; then fail "progress with --quiet"; else pass "no progress with --quiet"; fi
    script -qec "$GBR reference $SCENE ${SMALL[*]} --samples 2 -o $WORK/p-ref.exr" /dev/null > "$WORK/tty-ref.txt" 2>&1
    grep -qa "reference: 100% \[####################\]" "$WORK/tty-ref.txt" &&
        pass "the reference shows progress" || fail "the reference shows no progress"
else
    echo "note: 'script' (util-linux) not found; the terminal checks are skipped"
fi
unset GBR_PROGRESS_DELAY_S

finish
