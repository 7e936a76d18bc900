#!/usr/bin/env bash
# The optimised build, checked on its own (scripts/test.sh's `release` stage): gbr alone in
# Release (-O3, the `ci-release` preset, warnings as errors: some warnings appear only with
# the optimiser's analysis; compiled as unity files, 177 s of CPU against 400 s one file at a
# time, docs/hardening.md), then what the sanitized suite cannot check with it:
#  - the address-space limits of tests/cli/test_memory_limits.sh (`ulimit -v` cannot hold
#    ASan's shadow memory, so the suite skips them);
#  - README command 1's render of the built-in showcase, from an optimised binary.
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE_DIR="$PWD"

bash scripts/install-deps.sh
cmake --preset ci-release >/dev/null
cmake --build --preset ci-release -j"$(nproc)"
GBR="$SOURCE_DIR/build/ci-release/gbr"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

bash tests/cli/test_memory_limits.sh "$GBR" "$SOURCE_DIR" "$SOURCE_DIR/../shared/gltf-samples"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$GBR" render -o "$work/showcase.png"
[[ -s "$work/showcase.png" ]] || { echo "release-check: the showcase render wrote nothing" >&2; exit 1; }
echo "release-check: Release build, memory limits and the showcase render passed"
