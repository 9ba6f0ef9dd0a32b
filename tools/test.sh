#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit, API, conformance against Mesa).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$BUILD_DIR"
ctest --output-on-failure -j "$(nproc)"
