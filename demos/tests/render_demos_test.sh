#!/usr/bin/env bash
# Renders every demo scene headless into a temporary folder and checks each PNG exists and is not blank.
# Usage: render_demos_test.sh RENDER_DEMOS CHECK_PNG MIN_IMAGES
set -euo pipefail
render_demos="$1" check_png="$2" min_images="$3"

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

mapfile -t images < <("$render_demos" --out "$out")
if [ "${#images[@]}" -lt "$min_images" ]; then
  echo "render_demos wrote ${#images[@]} images, expected at least $min_images" >&2
  exit 1
fi
"$check_png" "${images[@]}"
