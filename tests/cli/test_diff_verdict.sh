# gbr diff: a last line PASS/FAIL naming each threshold with the measured value and the limit,
# consistent with the metrics printed above it and with the exit status; --tonemap and
# --exposure for the 8-bit measures; a warning when a PNG is compared with an EXR.
source "$(dirname "$0")/lib.sh" "$@"

S="$SOURCE_DIR/scenes"
for f in showcase ambient; do
    "$GBR" render "$S/$f.json" --size 48x27 -o "$WORK/$f.exr" -q || fail "render $f.exr"
done
"$GBR" render "$S/showcase.json" --size 48x27 -o "$WORK/showcase.png" -q || fail "render showcase.png"

# Identical: every check passes, PSNR is infinite.
expect_exit 0 "identical EXRs" -- "$GBR" diff --max-abs 0 --min-psnr 40 "$WORK/showcase.exr" "$WORK/showcase.exr"
[[ "$(tail -1 "$WORK/out.txt")" == "PASS: max-abs 0 <= 0; PASS: min-psnr inf >= 40" ]] &&
    pass "identical: verdict line" || fail "identical: last line is '$(tail -1 "$WORK/out.txt")'"

# Different scenes: the verdict repeats the printed max abs error and PSNR, and fails.
expect_exit 1 "different EXRs" -- "$GBR" diff --max-abs 0.001 --min-psnr 1 "$WORK/showcase.exr" "$WORK/ambient.exr"
max_abs=$(sed -n 's/^max abs error: //p' "$WORK/out.txt")
psnr=$(sed -n 's/^psnr 8-bit: \([^ ]*\) dB.*/\1/p' "$WORK/out.txt")
want="FAIL: max-abs $max_abs > 0.001; PASS: min-psnr $psnr >= 1"
[[ "$(tail -1 "$WORK/out.txt")" == "$want" ]] && pass "different: verdict names both thresholds with their values" ||
    fail "different: last line '$(tail -1 "$WORK/out.txt")', expected '$want'"
expect_exit 1 "only min-psnr, failing" -- "$GBR" diff --min-psnr 200 "$WORK/showcase.exr" "$WORK/ambient.exr"
[[ "$(tail -1 "$WORK/out.txt")" == "FAIL: min-psnr $psnr < 200" ]] && pass "one threshold, one check" ||
    fail "last line '$(tail -1 "$WORK/out.txt")'"
expect_exit 0 "no threshold: metrics only" -- "$GBR" diff "$WORK/showcase.exr" "$WORK/ambient.exr"
if grep -qE "^(PASS|FAIL)" "$WORK/out.txt"; then fail "a verdict without thresholds"; else pass "no verdict without thresholds"; fi
expect_exit 1 "--json carries the checks" -- "$GBR" diff --json --max-abs 0.001 "$WORK/showcase.exr" "$WORK/ambient.exr"
expect_stdout "\"checks\": \[\{\"name\": \"max-abs\", \"passed\": false, \"text\": \"max-abs $max_abs > 0.001\"\}\], \"pass\": false\}" "JSON checks and pass"
expect_exit 1 "--quiet prints nothing" -- "$GBR" diff -q --max-abs 0.001 "$WORK/showcase.exr" "$WORK/ambient.exr"
[[ ! -s "$WORK/out.txt" && ! -s "$WORK/err.txt" ]] && pass "quiet is quiet" || fail "quiet printed something"

# --tonemap and --exposure reach the 8-bit measures and are named in the PSNR line.
expect_exit 0 "--tonemap reinhard --exposure 2" -- "$GBR" diff --tonemap reinhard --exposure 2 "$WORK/showcase.exr" "$WORK/ambient.exr"
expect_stdout "^psnr 8-bit: .* dB \(reinhard, exposure 2\)$" "the PSNR line names the tonemap and exposure"
reinhard_psnr=$(sed -n 's/^psnr 8-bit: \([^ ]*\) dB.*/\1/p' "$WORK/out.txt")
[[ "$reinhard_psnr" != "$psnr" ]] && pass "the tonemap changes the PSNR ($psnr -> $reinhard_psnr)" || fail "PSNR unchanged by --tonemap"
expect_exit 2 "unknown --tonemap" -- "$GBR" diff --tonemap filmic "$WORK/showcase.exr" "$WORK/ambient.exr"
expect_stderr "^gbr: error: --tonemap: 'filmic' is not one of clamp, reinhard, aces" "unknown tonemap named"
for bad in 0 -1 inf; do
    expect_exit 2 "--exposure $bad" -- "$GBR" diff --exposure "$bad" "$WORK/showcase.exr" "$WORK/ambient.exr"
    expect_stderr "^gbr: error: --exposure: must be a finite number > 0, got $bad$" "--exposure $bad repeated"
done

# Different sizes: one line naming both files with their sizes, and no warning about what the
# (absent) numbers would measure, even for a PNG against an EXR.
"$GBR" render "$S/showcase.json" --size 32x18 -o "$WORK/small.exr" -q || fail "render small.exr"
expect_exit 2 "different sizes" -- "$GBR" diff "$WORK/showcase.png" "$WORK/small.exr"
[[ "$(cat "$WORK/err.txt")" == "gbr: error: cannot compare images of different sizes: $WORK/showcase.png is 48x27, $WORK/small.exr is 32x18" ]] &&
    pass "different sizes: one line naming both files and sizes" || { fail "different sizes said:"; sed 's/^/  | /' "$WORK/err.txt"; }

# A PNG against an EXR: a warning naming both; two EXRs or two PNGs: none.
expect_exit 0 "PNG against EXR" -- "$GBR" diff "$WORK/showcase.png" "$WORK/showcase.exr"
expect_stderr "^gbr: warning: .*showcase\.png is an 8-bit PNG .* and .*showcase\.exr a linear EXR" "mixed kinds warned"
expect_exit 0 "EXR against PNG" -- "$GBR" diff "$WORK/showcase.exr" "$WORK/showcase.png"
expect_stderr "showcase\.png is an 8-bit PNG" "warned in either order"
expect_exit 0 "PNG against PNG" -- "$GBR" diff "$WORK/showcase.png" "$WORK/showcase.png"
[[ ! -s "$WORK/err.txt" ]] && pass "no warning for PNG against PNG" || fail "warning for two PNGs"
finish
