#!/usr/bin/env bash
# README command 1: install what is missing, build gbr, render the built-in showcase scene
# to render.png in the current directory.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)" --target gbr
./build/release/gbr render -o render.png --verbose
echo "wrote $(pwd)/render.png"
