#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets at run time (nothing big is committed):
#   make_corpus.sh OUT_DIR SOURCE_DIR [GLTF_SAMPLES]
# OUT_DIR/<target>/ receives: scene_json: every scene file of scenes/ and tests/data;
# gltf: each sample .gltf bundled with the files it names (fuzz_inputs.h, kBundleFileMarker);
# glb: the sample .glb files up to 128 KiB; image: the samples' PNGs plus small PNG, JPEG and
# EXR files (every compression, tiled, layered, offset data window) made by oiiotool. Every
# target also gets the committed findings of tests/data/fuzz-regressions/<target>/.
set -euo pipefail
OUT="$1"
SRC="$2"
SAMPLES="${3:-$SRC/../shared/gltf-samples}"
mkdir -p "$OUT"/{scene_json,gltf,glb,image}

# Seeds keep their folder in their name: scenes/accuracy/point.json and scenes/point.json differ.
while IFS= read -r -d '' file; do
    relative="${file#"$SRC"/}"
    cp "$file" "$OUT/scene_json/${relative//\//_}"
done < <(find "$SRC/scenes" "$SRC/tests/data" -maxdepth 2 -name '*.json' -print0)

if [[ -d "$SAMPLES" ]]; then
    # A bundle per .gltf: the JSON, then "\n#gbr-file NAME\n" + bytes for each external uri.
    python3 - "$SAMPLES" "$OUT/gltf" <<'EOF'
import json, pathlib, sys, urllib.parse
samples, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
for gltf in sorted(samples.rglob("*.gltf")):
    data = gltf.read_bytes()
    doc = json.loads(data)
    bundle = bytearray(data)
    for item in doc.get("buffers", []) + doc.get("images", []):
        uri = item.get("uri", "")
        if not uri or uri.startswith("data:"):
            continue
        path = gltf.parent / urllib.parse.unquote(uri)
        if path.is_file():
            bundle += b"\n#gbr-file " + urllib.parse.unquote(uri).encode() + b"\n" + path.read_bytes()
    if len(bundle) <= 1 << 20:  # bigger seeds slow every execution down
        (out / (gltf.stem + ".bundle")).write_bytes(bundle)
EOF
    find "$SAMPLES" -name '*.glb' -size -128k -exec cp -t "$OUT/glb" {} +
    find "$SAMPLES" -name '*.png' -size -128k -exec cp -t "$OUT/image" {} +
fi

if command -v oiiotool >/dev/null; then
    img="$OUT/image"
    pattern=(--pattern checker:width=4:height=4 13x7 4)
    for c in none rle zips zip piz pxr24 b44 b44a dwaa dwab; do
        oiiotool "${pattern[@]}" -d half --compression "$c" -o "$img/rgba-half-$c.exr"
    done
    oiiotool "${pattern[@]}" -d float --compression zip -o "$img/rgba-float.exr"
    oiiotool "${pattern[@]}" -d uint32 --compression none -o "$img/rgba-uint.exr"
    oiiotool "${pattern[@]}" -d half --tile 8 8 -o "$img/rgba-tiled.exr"
    oiiotool --pattern constant:color=0.5 9x5 1 --chnames Y -d half -o "$img/luminance.exr"
    # Layered channels as `gbr dump` writes them.
    oiiotool --pattern constant:color=0.1,0.2,0.3,1,0.5,0.5,0.5,7 6x4 8 \
        --chnames R,G,B,A,N.X,N.Y,N.Z,object -d float -o "$img/layers.exr"
    oiiotool "${pattern[@]}" -d uint8 -o "$img/rgba8.png"
    oiiotool "${pattern[@]}" -d uint16 -o "$img/rgba16.png"
    oiiotool --pattern checker 11x6 1 -d uint8 -o "$img/grey8.png"
    oiiotool --pattern checker 11x6 2 -d uint16 -o "$img/grey-alpha16.png"
    oiiotool "${pattern[@]}" -d half --origin +3-2 -o "$img/data-window.exr"
    oiiotool --pattern checker 16x9 3 -d uint8 -o "$img/rgb.jpg"
    oiiotool --pattern checker 16x9 1 -d uint8 -o "$img/grey.jpg"
fi

for target in scene_json gltf glb image; do
    regressions="$SRC/tests/data/fuzz-regressions/$target"
    if [[ -d "$regressions" ]] && compgen -G "$regressions/*" >/dev/null; then
        cp -t "$OUT/$target" "$regressions"/*
    fi
    echo "corpus $target: $(find "$OUT/$target" -type f | wc -l) seeds"
done
