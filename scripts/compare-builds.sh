#!/usr/bin/env bash
# Renders every scene gbr ships or tests with (scenes/, scenes/accuracy/, tests/data/, the
# shared glTF samples) with two gbr binaries, both strategies, and compares the linear EXR
# images: a restructuring must leave every image unchanged (relative RMSE <= 1e-6; the report
# also counts the bit-identical ones). Every scene under both reference strategies
# (deferred-naive, forward); the scenes of scenes/ and tests/data/ also under the three culled
# ones (volumes, tiled, clustered), whose light loops and tables differ.
#   scripts/compare-builds.sh OLD_GBR NEW_GBR [SIZE]
# Exit 1 when any image differs by more than the tolerance.
set -euo pipefail
old="$1"; new="$2"; size="${3:-320x180}"
root="$(cd "$(dirname "$0")/.." && pwd)"
samples="$(cd "$root/.." && pwd)/shared/gltf-samples"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

scenes=("$root"/scenes/*.json "$root"/scenes/accuracy/*.json "$root"/tests/data/*.json)
if [[ -d "$samples" ]]; then
  while IFS= read -r f; do scenes+=("$f"); done < <(find "$samples" \( -name '*.gltf' -o -name '*.glb' \) | sort)
fi

failed=0; total=0; identical=0
compare() {  # label a.exr b.exr
  local json rel maxabs
  json="$("$new" diff "$2" "$3" --json 2>/dev/null || true)"
  read -r rel maxabs < <(python3 -c 'import json,sys
try:
    m=json.loads(sys.argv[1]); print(m.get("relative_rmse",-1), m.get("max_abs",-1))
except Exception: print(-1, -1)' "$json")
  total=$((total + 1))
  if python3 -c 'import sys; r=float(sys.argv[1]); sys.exit(0 if 0 <= r <= 1e-6 else 1)' "$rel"; then
    python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) == 0 else 1)' "$maxabs" && identical=$((identical + 1))
    printf '  ok    %-70s rel %-10s max %s\n' "$1" "$rel" "$maxabs"
  else
    failed=$((failed + 1))
    printf '  FAIL  %-70s rel %-10s max %s\n' "$1" "$rel" "$maxabs"
  fi
}

for scene in "${scenes[@]}"; do
  name="$(basename "$scene")"
  strategies=(deferred-naive forward)
  [[ "$scene" == "$root"/* ]] && strategies+=(volumes tiled clustered)
  for strategy in "${strategies[@]}"; do
    # A scene the old binary cannot load (an input a test generates, a newer format) is skipped.
    if ! "$old" render "$scene" --size "$size" --lighting "$strategy" --quiet -o "$work/old.exr" 2>"$work/old.err"; then
      echo "  skip  $name $strategy: the old binary cannot render it: $(head -c 200 "$work/old.err")"; continue
    fi
    "$new" render "$scene" --size "$size" --lighting "$strategy" --quiet -o "$work/new.exr" 2>"$work/new.err" ||
      { echo "  FAIL  $name $strategy: the new binary failed: $(cat "$work/new.err")"; failed=$((failed + 1)); continue; }
    compare "$name $strategy" "$work/new.exr" "$work/old.exr"
  done
done
echo "compare-builds: $total images, $identical bit-identical, $failed over the tolerance (relative RMSE 1e-6)"
[[ $failed -eq 0 ]]
