#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build everything with warnings as
# errors, run the whole test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci -j"$(nproc)"
# llvmpipe uses every core per context; two test processes at a time share them well.
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
ctest --preset ci -j2
