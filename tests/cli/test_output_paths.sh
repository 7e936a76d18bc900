# Every output path (-o, --stats) is checked before anything is loaded or rendered: a folder
# given as the file, a missing folder, a path under a file, and a place that takes no new
# files (/proc) each fail at once (exit 1) with their own message naming the path, and write
# nothing. The atomic write itself is test_atomic_output.sh's.
source "$(dirname "$0")/lib.sh" "$@"

SLOW="$SOURCE_DIR/scenes/many-lights.json"  # 1024 point lights at 1280x720
mkdir -p "$WORK/folder.png" "$WORK/folder.exr" "$WORK/folder.json"
printf 'x' > "$WORK/file"

# expect_refused DESCRIPTION PATTERN -- COMMAND...: exit 1, stderr matches PATTERN, and the run
# ends within 10 s although the same command with a good path renders for much longer (the
# forward render of many-lights.json took 45 s on the 2-core CI machine, a reference of it
# minutes): 10 s only separates "checked first" from "checked after the work", it measures
# nothing.
expect_refused() {
    local what="$1" pattern="$2"; shift 3
    expect_exit 1 "$what" -- timeout 10 "$@"
    expect_stderr "^gbr: error: $pattern" "$what: message"
}

for cmd in render dump reference; do
    ext=exr; [[ $cmd == render ]] && ext=png
    lighting=(--lighting forward); [[ $cmd != render ]] && lighting=()
    [[ $cmd == reference ]] && lighting=(--threads 1)
    expect_refused "$cmd: -o is a folder" "-o $WORK/folder\.$ext: cannot write the output here: it is a folder" -- \
        "$GBR" $cmd "$SLOW" "${lighting[@]}" -o "$WORK/folder.$ext"
    expect_refused "$cmd: -o in a missing folder" "-o $WORK/missing/x\.$ext: cannot write the output here: the folder $WORK/missing does not exist" -- \
        "$GBR" $cmd "$SLOW" "${lighting[@]}" -o "$WORK/missing/x.$ext"
    expect_refused "$cmd: -o under a file" "-o $WORK/file/x\.$ext: cannot write the output here: $WORK/file is not a folder" -- \
        "$GBR" $cmd "$SLOW" "${lighting[@]}" -o "$WORK/file/x.$ext"
    expect_refused "$cmd: -o in /proc" "-o /proc/x\.$ext: cannot write the output here: the folder /proc does not accept new files" -- \
        "$GBR" $cmd "$SLOW" "${lighting[@]}" -o "/proc/x.$ext"
    if grep -q "No such file" "$WORK/err.txt"; then fail "$cmd: /proc reads as 'No such file'"; else pass "$cmd: /proc is not 'No such file'"; fi
done
for cmd in render dump; do
    ext=exr; [[ $cmd == render ]] && ext=png
    expect_refused "$cmd: --stats in a missing folder" "--stats $WORK/missing/s\.json: cannot write the output here: the folder" -- \
        "$GBR" $cmd "$SLOW" -o "$WORK/good.$ext" --stats "$WORK/missing/s.json"
    expect_refused "$cmd: --stats is a folder" "--stats $WORK/folder\.json: cannot write the output here: it is a folder" -- \
        "$GBR" $cmd "$SLOW" -o "$WORK/good.$ext" --stats "$WORK/folder.json"
    [[ ! -e "$WORK/good.$ext" ]] && pass "$cmd: no image written when --stats is bad" || fail "$cmd: image written"
    expect_exit 2 "$cmd: --stats spelled as the same file as -o" -- \
        "$GBR" $cmd "$SLOW" -o "$WORK/same.$ext" --stats "$WORK/./same.$ext"
    expect_stderr "is the -o output too" "$cmd: same file named"
done

# Checked before the scene is even read: a broken scene with a bad output reports the output.
printf '{ "format": "gbr-scene/1", "objekts": [] }' > "$WORK/broken.json"
expect_exit 1 "output checked before the scene" -- "$GBR" render "$WORK/broken.json" -o "$WORK/missing/x.png"
expect_stderr "missing/x\.png" "the output is what is reported"
if grep -q objekts "$WORK/err.txt"; then fail "the scene was read first"; else pass "the scene was not read"; fi

leftovers=$(find "$WORK" -name '.*tmp*' | wc -l)
[[ "$leftovers" == 0 ]] && pass "no probe or temporary file left" || fail "$leftovers temporary files left"
expect_exit 0 "a good path still works" -- "$GBR" render --size 16x16 -o "$WORK/ok.png" --stats "$WORK/ok.json"
[[ -s "$WORK/ok.png" && -s "$WORK/ok.json" ]] && pass "both outputs written" || fail "outputs missing"
finish
