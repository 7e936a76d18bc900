# SPEC 11: exceeding a limit is exit 2 with a message, checked before anything is allocated
# (so it holds under a small `ulimit -v`), and running out of memory is exit 1 with a message,
# never a crash (std::bad_alloc used to end in "terminate called", exit 134). The ulimit
# checks are skipped in sanitizer builds, whose shadow memory needs terabytes of address space.
source "$(dirname "$0")/lib.sh" "$@"

SCENE="$SOURCE_DIR/scenes/point.json"
LIMITED=1
if ldd "$GBR" 2>/dev/null | grep -q 'libasan\|libtsan'; then
    echo "note: sanitizer build, the ulimit -v checks are skipped"
    LIMITED=0
fi

# expect_limited KIB CODE WHAT -- COMMAND...: runs COMMAND under ulimit -v KIB.
expect_limited() {
    local kib="$1" code="$2" what="$3"
    shift 4
    if ((LIMITED)); then
        expect_exit "$code" "$what (ulimit -v $kib)" -- bash -c 'ulimit -v "$0" && exec "$@"' "$kib" "$@"
        if grep -q "terminate called\|Aborted\|Segmentation" "$WORK/err.txt"; then
            fail "$what: crashed instead of reporting"
        fi
    else
        expect_exit "$code" "$what" -- "$@"
    fi
}

scene() {  # scene NAME JSON-BODY: writes a gbr-scene/1 file
    printf '{ "format": "gbr-scene/1", %s }' "$2" > "$WORK/$1.json"
}

# --- Limits: exit 2, before allocation (1 GiB of address space is plenty for the checks) ---
expect_limited 1000000 2 "--size above 16384" -- "$GBR" reference "$SCENE" --size 16385x8 -o "$WORK/a.exr"
expect_stderr "--size: each side must be in 1..16384" "--size limit named"
scene side '"image": { "width": 16385, "height": 8 }'
expect_limited 1000000 2 "image.width above 16384" -- "$GBR" reference "$WORK/side.json" -o "$WORK/a.exr"
expect_stderr "side.json: image.width: must be an integer in 1..16384, got 16385" "image side limit named"

box='"box": { "min": [0, 0, 0], "max": [1, 1, 1] }'
scene lights "\"lights\": [ { \"generate\": \"point\", \"count\": 1048576, $box },
                            { \"type\": \"point\", \"position\": [0, 1, 0] } ]"
expect_limited 1000000 2 "1048576 generated lights plus one" -- "$GBR" reference "$WORK/lights.json" -o "$WORK/a.exr"
expect_stderr "lights.json: lights\[1\]: the scene would have 1048577 lights, more than the limit of 1048576" \
    "light limit counts the generator's lights"
scene generator "\"lights\": [ { \"generate\": \"spot\", \"count\": 2000000000, $box } ]"
expect_limited 1000000 2 "generator count 2e9" -- "$GBR" reference "$WORK/generator.json" -o "$WORK/a.exr"
expect_stderr "generator.json: lights\[0\]\.count: must be an integer in 1..1048576" "generator count limit named"
scene segments '"objects": [ { "mesh": "sphere", "segments": 1000000 } ]'
expect_limited 1000000 2 "sphere segments 1e6" -- "$GBR" reference "$WORK/segments.json" -o "$WORK/a.exr"
expect_stderr "segments.json: objects\[0\]\.segments: must be an integer in 3..1024" "segments limit named"

# An image 16385 pixels wide is a few hundred bytes of PNG; it must be refused from its header.
python3 - "$WORK/wide.png" <<'EOF'
import struct, sys, zlib
w, h = 16385, 1
def chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
raw = b"".join(b"\0" + b"\x80" * (w * 3) for _ in range(h))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
EOF
scene texture '"materials": { "m": { "texture": "wide.png" } }, "objects": [ { "mesh": "cube", "material": "m" } ]'
expect_limited 1000000 2 "texture 16385 wide" -- "$GBR" reference "$WORK/texture.json" -o "$WORK/a.exr"
expect_stderr "wide.png: image is 16385x1, sides must be 1..16384" "texture size limit named"
expect_limited 1000000 2 "diff of a PNG 16385 wide" -- "$GBR" diff "$WORK/wide.png" "$WORK/wide.png"
expect_stderr "wide.png: image size 16385x1 is outside 1..16384" "diff image size limit named"

# glTF counts against buffer sizes: an accessor claiming 1e9 vertices in a 36-byte buffer.
cat > "$WORK/count.gltf" <<'EOF'
{ "asset": { "version": "2.0" }, "scene": 0, "scenes": [ { "nodes": [0] } ],
  "nodes": [ { "mesh": 0 } ], "meshes": [ { "primitives": [ { "attributes": { "POSITION": 0 } } ] } ],
  "buffers": [ { "byteLength": 36,
    "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA" } ],
  "bufferViews": [ { "buffer": 0, "byteLength": 36 } ],
  "accessors": [ { "bufferView": 0, "componentType": 5126, "count": 1000000000, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0] } ] }
EOF
expect_limited 1000000 2 "glTF accessor count beyond its buffer" -- "$GBR" reference "$WORK/count.gltf" -o "$WORK/a.exr"
expect_stderr "count.gltf: meshes\[0\]\.primitives\[0\]: accessors\[0\] \(POSITION\): byteOffset \+ \(count-1\)\*stride \+ elementSize = " \
    "accessor bound names the mesh, accessor and sizes"

# --- Out of memory: exit 1 with a message ---
if ((LIMITED)); then
    # 24 tori of about 1024 segments: some 1.5 GB of vertices from a 1 KB file, legal but more
    # than 1 GB of address space holds (SPEC 11: primitives up to what memory holds).
    objects=""
    for s in $(seq 1001 1024); do objects+="${objects:+, }{ \"mesh\": \"torus\", \"segments\": $s }"; done
    scene tori "\"objects\": [ $objects ]"
    expect_limited 1000000 1 "scene larger than memory" -- "$GBR" reference "$WORK/tori.json" --size 8x8 -o "$WORK/a.exr"
    expect_stderr "out of memory" "scene larger than memory: says out of memory"
    expect_limited 2000000 1 "reference image larger than memory" -- \
        "$GBR" reference "$SCENE" --size 16384x16384 -q -o "$WORK/a.exr"
    expect_stderr "reference: out of memory for a 16384x16384 image" "reference image size named"
    # A GPU render whose targets and readback do not fit: 64 M pixels of a 52-byte G-buffer, a
    # 16-byte radiance target and its 16-byte readback, about 5.4 GB.
    expect_limited 4000000 1 "render larger than memory" -- \
        "$GBR" render "$SCENE" --size 8000x8000 -o "$WORK/a.png"
    expect_stderr "memory|bytes" "render larger than memory: says why"
    [[ ! -e "$WORK/a.exr" && ! -e "$WORK/a.png" ]] && pass "nothing written after running out of memory" ||
        fail "an output was written although the run failed"
fi
finish
