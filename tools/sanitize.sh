#!/usr/bin/env bash
# The unit and API tests under AddressSanitizer and UndefinedBehaviorSanitizer, outside any other
# build: configures build-asan (SANITIZE_BUILD_DIR to change it) with SWGL_SANITIZE=address,undefined,
# builds everything and runs `ctest -L 'unit|api'`. Any report stops its program, so its test fails.
# The conformance, GLX, EGL and piglit tests are left out: they start (or load Mesa into) programs that
# are not instrumented. Usage: tools/sanitize.sh [extra ctest arguments]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SANITIZE_BUILD_DIR:-$root/build-asan}"
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# -O2 -g: stack traces with lines, at about the speed the tests are written for.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWGL_SANITIZE=address,undefined "${launcher[@]}" > /dev/null
cmake --build "$build" -j "$(nproc)"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd "$build"
ctest -L 'unit|api' --output-on-failure -j "$(nproc)" "$@"
