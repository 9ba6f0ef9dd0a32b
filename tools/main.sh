#!/usr/bin/env bash
# The main job: build if needed, render the demo scenes through our library into PNG files, and say
# where they are. Also renders the conformance catalogue through Mesa and through us, with the report.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

OUT_DIR="${OUT_DIR:-$SWGL_ROOT/out}"
mkdir -p "$OUT_DIR/demos" "$OUT_DIR/conformance"/{llvmpipe,softpipe,swgl}

"$BUILD_DIR/demos/render_demos" --out "$OUT_DIR/demos"
mkdir -p "$OUT_DIR/lighting" && "$BUILD_DIR/bench/lighting_accuracy" --out "$OUT_DIR/lighting"

runner="$BUILD_DIR/tests/conformance/conformance_runner"
"$runner" --out "$OUT_DIR/conformance/llvmpipe" > /dev/null
GALLIUM_DRIVER=softpipe "$runner" --out "$OUT_DIR/conformance/softpipe" > /dev/null
LD_LIBRARY_PATH="$BUILD_DIR/lib" "$runner" --out "$OUT_DIR/conformance/swgl" > /dev/null
"$BUILD_DIR/tests/conformance/conformance_compare" report \
  --llvmpipe "$OUT_DIR/conformance/llvmpipe" --softpipe "$OUT_DIR/conformance/softpipe" \
  --candidate "$OUT_DIR/conformance/swgl" --scene-list "$BUILD_DIR/tests/conformance/scenes.txt" \
  --out "$OUT_DIR/conformance/report" || true

echo
echo "Demo images (rendered by swgl):   $OUT_DIR/demos/*.png"
echo "Lighting accuracy (flat|Gouraud|Phong vs double reference): $OUT_DIR/lighting/lighting_accuracy.html"
echo "Conformance images and report:     $OUT_DIR/conformance/report/index.html"
