#!/bin/sh
# Builds the command-stream fuzzer (tests/fuzz/README.md) in build-fuzz with clang and runs it for
# $1 seconds (default 60) in this one process, starting from the committed corpus (-jobs would start
# workers and write fuzz-N.log here). New inputs go to
# build-fuzz/fuzz_corpus, findings to build-fuzz/fuzz_findings/.
set -eu
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086 # the launcher options are words
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DSWGL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo $launcher
ninja -C "$build" -j2 swgl_command_fuzz
mkdir -p "$build/fuzz_corpus" "$build/fuzz_findings"
exec "$build/tests/fuzz/swgl_command_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -malloc_limit_mb=512 -print_final_stats=1 -print_funcs=0 \
  -artifact_prefix="$build/fuzz_findings/" "$build/fuzz_corpus" "$root/tests/fuzz/corpus"
