#!/usr/bin/env bash
# Starts a private Xvfb, runs one GLFW demo on swgl's libGL.so.1 for a few frames with a screenshot, and
# checks the screenshot is not blank. Exits 77 (CTest skip) when the demo cannot open a GL window.
# Usage: glfw_demo_test.sh DEMO CHECK_PNG LIB_DIR [KEEP_SCREENSHOT_AS]
set -euo pipefail
demo="$1" check_png="$2" lib_dir="$3" keep_as="${4:-}"
skip=77

work="$(mktemp -d)"
xvfb_pid=""
cleanup() {
  if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# -displayfd makes Xvfb pick a free display and write its number to fd 3 once it accepts clients.
Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 100); do
  [ -s "$work/display" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { echo "Xvfb failed to start:" >&2; cat "$work/xvfb.log" >&2; exit 1; }
  sleep 0.1
done
display="$(tr -d '[:space:]' < "$work/display")"
[ -n "$display" ] || { echo "Xvfb gave no display number" >&2; exit 1; }

status=0
DISPLAY=":$display" LD_LIBRARY_PATH="$lib_dir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  timeout 120 "$demo" --frames 5 --screenshot "$work/shot.png" || status=$?
if [ "$status" -eq "$skip" ]; then
  echo "SKIP: $(basename "$demo") could not open a GL window on Xvfb :$display through $lib_dir/libGL.so.1" \
       "(swgl's GLX is missing or incomplete)"
  exit "$skip"
fi
[ "$status" -eq 0 ] || { echo "$(basename "$demo") exited with status $status" >&2; exit 1; }
"$check_png" "$work/shot.png"
if [ -n "$keep_as" ]; then mkdir -p "$(dirname "$keep_as")" && cp "$work/shot.png" "$keep_as"; fi
