# --exposure X|auto (SPEC 1; issue 23, item 2): on gbr render's PNG output and in gbr view.
# - A glTF lit by a bright KHR_lights_punctual lamp (200 cd one metre over a cube and a plane:
#   the stand-in for the Khronos LightsPunctualLamp, whose shade clips at a peak of 102) is all
#   white at exposure 1 and warns; with --exposure auto its model's median sRGB value lies in
#   0.3..0.7 and fewer than 1.5% of its pixels clip (the 99th percentile maps to 0.9, so at most
#   1% can), and --verbose says the factor.
# - --exposure 0.5 halves the linear values before the tonemap: on a clamp scene every
#   unclipped channel's decoded value is half of exposure 1's, within one 8-bit step on each
#   side; on an aces scene the PNG is the one a copy of the scene with "exposure": 0.5 gives.
# - Bad values exit 2; an EXR output warns that it stays linear.
# - gbr view (under xvfb-run, when there is one): its screenshot with --exposure 0.5 and with
#   auto matches gbr render's PNG within one code (the GPU's float against the CPU's double).
source "$(dirname "$0")/lib.sh" "$@"
HERE="$(dirname "$0")"
SIZE=(--size 160x90)
PNG="$HERE/png_stats.py"

python3 "$HERE/make_gltf.py" "$WORK/lamp.gltf" --light 200 || fail "make lamp.gltf"

# --- the bright lamp -------------------------------------------------------------------------
expect_exit 0 "render the lamp at exposure 1" -- "$GBR" render "$WORK/lamp.gltf" "${SIZE[@]}" -o "$WORK/e1.png"
expect_stderr "warning: .*lamp\.gltf: [0-9]+% of the lit pixels are white at exposure 1 .*candela.*--exposure auto" \
    "exposure 1 on the lamp warns and suggests --exposure auto"
read -r _ n _ med _ clip < <(python3 "$PNG" stats "$WORK/e1.png")
echo "exposure 1: $n model pixels, median sRGB $med, clipped $clip"
python3 -c "import sys; sys.exit(0 if float('$clip') > 0.5 else 1)" &&
    pass "exposure 1 clips most of the lamp's model (the problem)" || fail "exposure 1 clipped only $clip"

expect_exit 0 "render the lamp with --exposure auto" -- \
    "$GBR" render "$WORK/lamp.gltf" "${SIZE[@]}" -o "$WORK/auto.png" --exposure auto --verbose
expect_stderr "--exposure auto: factor 0\.0[0-9]+ \(the 99th percentile of [0-9]+ lit pixels' luminance, [0-9.]+, maps to 0\.9\)" \
    "--verbose says the auto factor"
if grep -q "lit pixels are white" "$WORK/err.txt"; then fail "--exposure auto still warns about clipping"; else
    pass "--exposure auto: no clipping warning"; fi
read -r _ n _ med _ clip < <(python3 "$PNG" stats "$WORK/auto.png")
echo "exposure auto: $n model pixels, median sRGB $med, clipped $clip"
python3 -c "import sys; m, c = float('$med'), float('$clip'); sys.exit(0 if 0.3 <= m <= 0.7 and c < 0.015 else 1)" &&
    pass "auto: the lamp is readable (median $med in 0.3..0.7, clipped $clip < 0.015)" ||
    fail "auto: median $med, clipped $clip (want 0.3..0.7 and < 0.015)"

# --- a number ----------------------------------------------------------------------------------
expect_exit 0 "point.json at exposure 1" -- "$GBR" render "$SOURCE_DIR/scenes/point.json" "${SIZE[@]}" -o "$WORK/p1.png" --quiet
expect_exit 0 "point.json at --exposure 0.5" -- \
    "$GBR" render "$SOURCE_DIR/scenes/point.json" "${SIZE[@]}" -o "$WORK/p05.png" --exposure 0.5 --quiet
read -r _ n _ ratio _ worst < <(python3 "$PNG" ratio "$WORK/p05.png" "$WORK/p1.png")
echo "--exposure 0.5 / 1 on point.json (clamp): $n channels, median ratio $ratio, worst $worst steps"
python3 -c "import sys; r, w = float('$ratio'), float('$worst'); sys.exit(0 if abs(r - 0.5) < 0.01 and w <= 1.0 else 1)" &&
    pass "--exposure 0.5 halves the linear values (ratio $ratio, every channel within its 8-bit steps)" ||
    fail "--exposure 0.5: ratio $ratio, worst $worst steps"

sed 's/"exposure": 1.0/"exposure": 0.5/' "$SOURCE_DIR/scenes/showcase.json" > "$WORK/showcase-half.json"
grep -q '"exposure": 0.5' "$WORK/showcase-half.json" || fail "edit of showcase.json did not apply"
"$GBR" render "$SOURCE_DIR/scenes/showcase.json" "${SIZE[@]}" -o "$WORK/sc05.png" --exposure 0.5 --quiet
"$GBR" render "$WORK/showcase-half.json" "${SIZE[@]}" -o "$WORK/sch.png" --quiet
"$GBR" render "$SOURCE_DIR/scenes/showcase.json" "${SIZE[@]}" -o "$WORK/sc1.png" --quiet
cmp -s "$WORK/sc05.png" "$WORK/sch.png" && pass "--exposure 0.5 on an aces scene = the scene's exposure 0.5" ||
    fail "--exposure 0.5 differs from the scene's exposure 0.5"
cmp -s "$WORK/sc05.png" "$WORK/sc1.png" && fail "--exposure 0.5 changed nothing" || pass "--exposure 0.5 changes the PNG"

for bad in abc 0 -1 nan inf 1e999 2x; do
    expect_exit 2 "--exposure $bad refused" -- "$GBR" render "${SIZE[@]}" -o "$WORK/bad.png" --exposure "$bad"
    expect_stderr "--exposure: expected a finite number > 0 or auto, got '$bad'" "--exposure $bad: message repeats the value"
done
expect_exit 0 "--exposure with an EXR output" -- "$GBR" render --size 16x9 -o "$WORK/a.exr" --exposure 2
expect_stderr "warning: --exposure 2: .*a\.exr is an EXR, which holds the linear radiance unscaled" "an EXR output warns"

# --- the viewer --------------------------------------------------------------------------------
if command -v xvfb-run >/dev/null; then
    VIEW=(xvfb-run -a -s "-screen 0 640x480x24" "$GBR" view)
    for e in 0.5 auto; do
        expect_exit 0 "view --exposure $e" -- "${VIEW[@]}" "$WORK/lamp.gltf" "${SIZE[@]}" --frames 2 --exposure "$e" \
            --screenshot "$WORK/view-$e.png" --verbose
        [[ "$e" == auto ]] && expect_stderr "--exposure auto: factor 0\.0[0-9]+ " "view --verbose says the auto factor"
        "$GBR" render "$WORK/lamp.gltf" "${SIZE[@]}" -o "$WORK/render-$e.png" --exposure "$e" --quiet
        read -r _ largest _ differing < <(python3 "$PNG" maxdiff "$WORK/view-$e.png" "$WORK/render-$e.png")
        echo "view against render at --exposure $e: largest difference $largest/255, $differing channels differ"
        [[ "$largest" =~ ^[01]$ ]] && pass "view --exposure $e matches render within 1/255" ||
            fail "view --exposure $e: differs from render by $largest/255"
    done
    cmp -s "$WORK/view-0.5.png" "$WORK/view-auto.png" && fail "view: auto and 0.5 look the same" ||
        pass "view: auto and 0.5 differ"
else
    echo "note: xvfb-run not found; gbr view's --exposure is not checked"
fi

finish
