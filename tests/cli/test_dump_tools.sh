# gbr dump (SPEC 7) read by the tools users look at dumps with: exrheader (OpenEXR) and
# oiiotool/idiff (OpenImageIO). They must see the layer.channel names and the camera
# attributes, the beauty must be the `gbr render` image bit for bit, and a half dump of an
# HDR scene must hold no Inf (SPEC 4.3), with exactly one warning.
source "$(dirname "$0")/lib.sh" "$@"

for tool in exrheader oiiotool idiff; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "skipped: $tool not installed (packages openexr, openimageio-tools; scripts/install-deps.sh)"
        exit 77
    fi
done

SIZE=(--size 96x54)
expect_exit 0 "dump of the showcase" -- "$GBR" dump --quiet "${SIZE[@]}" -o "$WORK/dump.exr"

# exrheader: every layer.channel, FLOAT, the camera matrices and gbr's own attributes.
exrheader "$WORK/dump.exr" >"$WORK/header.txt" 2>&1 || fail "exrheader cannot read the dump"
for ch in R G B A albedo.R albedo.G albedo.B N.X N.Y N.Z P.X P.Y P.Z Z ambient.R diffuse.G \
          specular.B emission.R material.X object.X primitive.X lights.X; do
    grep -qE "^ +$ch, +32-bit floating-point" "$WORK/header.txt" && pass "exrheader lists $ch as float" ||
        fail "exrheader does not list $ch as 32-bit float"
done
for attr in worldToCamera worldToNDC gbr.projection gbr.version gbr.scene gbr.cameraPosition; do
    grep -qE "^$attr \(" "$WORK/header.txt" && pass "exrheader shows $attr" || fail "exrheader lacks $attr"
done
grep -qE "^channels \(type chlist\)" "$WORK/header.txt" && pass "single part with a channel list" ||
    fail "no channel list in the header"
grep -qE "^gbr.version \(type string\): \"[0-9]+\.[0-9]+\.[0-9]+\"" "$WORK/header.txt" &&
    pass "gbr.version is a version" || fail "gbr.version is not a version"

# oiiotool: the same names (OpenImageIO groups them into layers by the part before the dot).
oiiotool --info -v "$WORK/dump.exr" >"$WORK/info.txt" 2>&1 || fail "oiiotool --info cannot read the dump"
grep -q "30 channel" "$WORK/info.txt" && pass "oiiotool counts 30 channels" ||
    { fail "oiiotool does not count 30 channels"; head -5 "$WORK/info.txt" | sed 's/^/  | /'; }
for name in albedo.R N.X P.Z Z ambient.G specular.B material.X lights.X worldToCamera worldToNDC; do
    grep -qF "$name" "$WORK/info.txt" && pass "oiiotool --info -v shows $name" || fail "oiiotool --info -v lacks $name"
done

# The beauty (R, G, B, A of the dump) is the image `gbr render` writes, identical.
expect_exit 0 "render of the showcase to EXR" -- "$GBR" render --quiet "${SIZE[@]}" -o "$WORK/render.exr"
oiiotool "$WORK/dump.exr" --ch R,G,B,A -o "$WORK/beauty.exr" >"$WORK/out.txt" 2>&1 ||
    fail "oiiotool cannot extract R,G,B,A"
if idiff -fail 0 -warn 0 "$WORK/beauty.exr" "$WORK/render.exr" >"$WORK/idiff.txt" 2>&1; then
    pass "idiff: dump beauty identical to gbr render"
else
    fail "idiff: dump beauty differs from gbr render"; sed 's/^/  | /' "$WORK/idiff.txt" | head -20
fi

# A layer of the dump extracted to PNG, as docs/gbuffer-dump.md shows.
oiiotool "$WORK/dump.exr" --ch N.X,N.Y,N.Z --mulc 0.5 --addc 0.5 -d uint8 -o "$WORK/normals.png" \
    >"$WORK/out.txt" 2>&1 && [[ -s "$WORK/normals.png" ]] && pass "normals extracted to PNG" ||
    { fail "oiiotool cannot extract N to PNG"; sed 's/^/  | /' "$WORK/out.txt" | head -5; }

# --layers: only those channels reach the file.
expect_exit 0 "dump --layers Z,albedo" -- "$GBR" dump --quiet "${SIZE[@]}" --layers Z,albedo -o "$WORK/few.exr"
exrheader "$WORK/few.exr" >"$WORK/few.txt" 2>&1
got=$(grep -cE "^ +[A-Za-z.]+, +32-bit floating-point" "$WORK/few.txt")
[[ "$got" == 4 ]] && pass "--layers Z,albedo writes 4 channels" || fail "--layers Z,albedo writes $got channels, not 4"

# Half dump of an HDR scene: emission 1e6 is beyond half's 65504. The colour channels
# saturate at 65504 (no Inf), Z keeps its +Inf background in float, one warning.
cat >"$WORK/hdr.json" <<'EOF'
{
  "format": "gbr-scene/1",
  "image": { "width": 64, "height": 36, "background": [0, 0, 0] },
  "camera": { "position": [0, 0, 3], "target": [0, 0, 0], "fov_y_deg": 40 },
  "ambient": [0.1, 0.1, 0.1],
  "materials": { "sun": { "color": [1, 1, 1], "emission": [1000000, 1000000, 1000000] } },
  "lights": [ { "type": "directional", "direction": [0, 0, -1] } ],
  "objects": [ { "mesh": "sphere", "material": "sun" } ]
}
EOF
expect_exit 0 "half dump of an HDR scene" -- "$GBR" dump "$WORK/hdr.json" --half -o "$WORK/hdr.exr"
warnings=$(grep -c "saturated" "$WORK/err.txt")
[[ "$warnings" == 1 ]] && pass "one saturation warning" ||
    { fail "$warnings saturation warnings, expected 1"; sed 's/^/  | /' "$WORK/err.txt" | head -10; }
exrheader "$WORK/hdr.exr" >"$WORK/hdr.txt" 2>&1
grep -qE "^ +R, +16-bit floating-point" "$WORK/hdr.txt" && pass "half dump: R is half" || fail "half dump: R is not half"
grep -qE "^ +emission.R, +16-bit floating-point" "$WORK/hdr.txt" && pass "half dump: emission.R is half" ||
    fail "half dump: emission.R is not half"
grep -qE "^ +Z, +32-bit floating-point" "$WORK/hdr.txt" && pass "half dump: Z stays float" || fail "half dump: Z is not float"
oiiotool "$WORK/hdr.exr" --ch R,G,B,emission.R,emission.G,emission.B,ambient.R,diffuse.R,specular.R \
    --printstats >"$WORK/stats.txt" 2>&1 || fail "oiiotool --printstats cannot read the half dump"
# oiiotool prints one "Stats InfCount: n n n ..." line, one count per channel.
inf_line=$(grep -E "Stats InfCount:" "$WORK/stats.txt")
if [[ -z "$inf_line" ]]; then
    fail "oiiotool --printstats printed no InfCount"; sed 's/^/  | /' "$WORK/stats.txt" | head -20
elif [[ -z "$(echo "${inf_line#*:}" | tr -d ' 0')" ]]; then
    pass "no Inf in the half colour channels ($inf_line)"
else
    fail "Inf in the half colour channels: $inf_line"
fi
oiiotool "$WORK/hdr.exr" --ch R --printstats 2>&1 | grep -qE "Stats Max: *65504(\.0*)? " && pass "R saturates at 65504" ||
    fail "R does not saturate at 65504"
finish
