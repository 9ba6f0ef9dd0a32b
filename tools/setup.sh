#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, if any is missing, then configures and
# builds. Sourced by tools/main.sh and tools/test.sh; BUILD_DIR may be set by the caller.
set -euo pipefail

SWGL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$SWGL_ROOT/build}"

packages=(
  cmake ninja-build g++ python3 pkg-config clang-format
  libosmesa6-dev      # Mesa's OSMesa: the reference we compare against (never linked into our library)
  libopenimageio-dev  # PNG files and image differences
  libgtest-dev libbenchmark-dev
  khronos-api         # gl.xml / glx.xml, the source of the generated headers
  libglfw3-dev libx11-dev libxext-dev xvfb mesa-utils
  freeglut3-dev libglu1-mesa-dev  # freeglut and GLU programs run on our libraries in the tests
  libegl-dev xscreensaver-gl  # EGL headers (no egl.xml in khronos-api) and the EGL programs tests/egl runs
  piglit              # tests/piglit: the GL 1.x piglit tests, on ours and on Mesa
  python3-matplotlib  # bench/plots.py: the run-time-against-error plots
  libglvnd-core-dev python3-opengl  # glvnd's vendor ABI headers (src/platform/glvnd); PyOpenGL (tests/glvnd)
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi

jobs="$(nproc)"
cmake -S "$SWGL_ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$BUILD_DIR" -j "$jobs"
