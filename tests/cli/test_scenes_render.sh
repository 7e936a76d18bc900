# Every scene in scenes/ renders to PNG and EXR on both headless backends; info describes it.
source "$(dirname "$0")/lib.sh" "$@"

for backend in egl osmesa; do
    expect_exit 0 "info on $backend" -- "$GBR" info --backend "$backend"
    expect_stdout "^GL version: 4\.[5-9]" "info prints the GL version ($backend)"
    expect_stdout "^GL renderer: " "info prints the renderer ($backend)"
    for scene in "$SOURCE_DIR"/scenes/*.json; do
        name=$(basename "$scene" .json)
        for ext in png exr; do
            expect_exit 0 "$name.$ext on $backend" -- "$GBR" render "$scene" --backend "$backend" \
                --size 64x36 -o "$WORK/$name.$ext" --stats "$WORK/$name.json"
            [[ -s "$WORK/$name.$ext" ]] || fail "$name.$ext is empty"
        done
        grep -q '"pixel_light_pairs"' "$WORK/$name.json" && pass "$name stats written" || fail "$name stats lack counters"
    done
done
expect_exit 0 "info SCENE" -- "$GBR" info "$SOURCE_DIR/scenes/showcase.json"
expect_stdout "skip +transparency: no transparent material" "info SCENE prints the plan"
expect_exit 0 "--explain" -- "$GBR" render "$SOURCE_DIR/scenes/directional.json" --size 32x18 --explain -o "$WORK/x.png"
expect_stdout "shader variant: directional" "directional-only scene compiles only directional lights"
finish
