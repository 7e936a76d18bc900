# SPEC 1 exit codes: 0 success, 2 bad usage or input, 3 no GL context; messages name the
# file, the place and the problem.
source "$(dirname "$0")/lib.sh" "$@"

expect_exit 0 "render the built-in showcase" -- "$GBR" render --size 64x36 -o "$WORK/a.png"
[[ -s "$WORK/a.png" ]] && pass "PNG written" || fail "no PNG written"
expect_exit 0 "--version" -- "$GBR" --version
expect_stdout "gbr [0-9]+\.[0-9]+\.[0-9]+ .*egl-device.*osmesa" "--version names build type and backends"
for cmd in render info; do
    expect_exit 0 "$cmd --help" -- "$GBR" $cmd --help
done
expect_exit 2 "no subcommand" -- "$GBR"
expect_exit 2 "unknown option" -- "$GBR" render --no-such-option
expect_exit 2 "bad --size" -- "$GBR" render --size 0x10 -o "$WORK/b.png"
expect_stderr "--size" "bad --size is named"
expect_exit 2 "bad --tile-size" -- "$GBR" render --tile-size 5 --size 64x36 -o "$WORK/b.png"
expect_stderr "--tile-size" "bad --tile-size is named"
expect_exit 0 "--tile-size 8" -- "$GBR" render --lighting tiled --tile-size 8 --size 64x36 -o "$WORK/t8.png"
expect_exit 2 "unknown output type" -- "$GBR" render -o "$WORK/b.txt"
expect_stderr "b.txt: unknown output type" "output type error names the file"
expect_exit 2 "missing scene file" -- "$GBR" render "$WORK/missing.json" -o "$WORK/b.png"
expect_stderr "missing.json" "missing scene is named"

printf '{ "format": "gbr-scene/1", "lights": [ { "type": "point", "position": [0,1,0], "attenuation": [0,0,0] } ] }' > "$WORK/bad.json"
expect_exit 2 "invalid attenuation" -- "$GBR" render "$WORK/bad.json" -o "$WORK/b.png"
expect_stderr "bad.json: lights\[0\]\.attenuation: " "error names file and JSON path"
printf '{ "format": "gbr-scene/1", "objekts": [] }' > "$WORK/typo.json"
expect_exit 2 "unknown key" -- "$GBR" render "$WORK/typo.json" -o "$WORK/b.png"
expect_stderr "typo.json: .*objekts" "unknown key is named"
printf '{ "format": "gbr-scene/1", ' > "$WORK/truncated.json"
expect_exit 2 "truncated JSON" -- "$GBR" render "$WORK/truncated.json" -o "$WORK/b.png"
expect_stderr "truncated.json" "truncated JSON names the file"

expect_exit 2 "unknown command" -- "$GBR" frob
expect_stderr "unknown command 'frob'" "unknown command is named"
expect_exit 2 "unknown strategy" -- "$GBR" render --lighting volume -o "$WORK/b.png"
expect_exit 2 "--stats on the image output" -- "$GBR" render --size 16x16 -o "$WORK/same.png" --stats "$WORK/same.png"
[[ ! -e "$WORK/same.png" ]] && pass "nothing written when --stats is the output" || fail "same.png written"
expect_exit 2 "diff with a NaN threshold" -- "$GBR" diff --max-abs nan "$WORK/a.png" "$WORK/a.png"
expect_exit 0 "diff of a file with itself" -- "$GBR" diff --max-abs 0 "$WORK/a.png" "$WORK/a.png"

# No EGL vendor library and no OSMesa choice: every EGL backend fails -> exit 3.
expect_exit 3 "no GL context" -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json \
    "$GBR" render --backend egl --size 16x16 -o "$WORK/c.png"
expect_stderr "egl-device: .*" "exit 3 lists egl-device"
expect_stderr "egl-surfaceless: .*" "exit 3 lists egl-surfaceless"
finish
