#!/usr/bin/env bash
# Installs every Debian 12 package gbr needs to build, test and run headless.
# Idempotent: a machine that already has them only pays for one dpkg query.
# --fuzz adds the toolchain of scripts/fuzz.sh (clang 16 with libFuzzer and the sanitizer
# runtimes, llvm-symbolizer for readable reports).
# --blender (or GBR_BLENDER=1) adds Blender (Debian 12: 3.4.1, ~88 MB to download), which
# tests/cli/test_blender_layers.sh needs to check that Blender lists every layer of a dump;
# without it that test is skipped (docs/hardening.md). CI does not install it.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  # the CI presets' generator: it compiles a library's files while the one it links against
  # is still building, where Make builds one target at a time (docs/hardening.md)
  ninja-build
  # GL: headers, EGL (glvnd), OSMesa, Mesa's llvmpipe driver, the glad 2 loader generator
  libgl-dev libegl-dev libegl1-mesa-dev libosmesa6-dev libgl1-mesa-dri python3-glad
  # libraries
  libglfw3-dev libglm-dev libtinygltf-dev libopenexr-dev python3-imath
  nlohmann-json3-dev libstb-dev libcli11-dev
  # tests: GoogleTest, offline GLSL validation, third-party EXR readers, a display for the viewer
  libgtest-dev glslang-tools openexr openimageio-tools xvfb xauth
  # gbr bench: the plots (scripts/plot_bench.py)
  python3-matplotlib
  # tests/slurm: a one-node Slurm cluster with munge authentication, started by the test itself
  # (the package's own service start is refused harmlessly where PID 1 is not systemd)
  slurm-wlm munge
)

FUZZ_PACKAGES=(clang-16 libclang-rt-16-dev llvm-16)
[[ "${GBR_BLENDER:-0}" == 1 ]] && PACKAGES+=(blender)
for arg in "$@"; do
  case "$arg" in
    --fuzz) PACKAGES+=("${FUZZ_PACKAGES[@]}") ;;
    --blender) PACKAGES+=(blender) ;;
    *) echo "install-deps: unknown option $arg (known: --fuzz, --blender)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
