#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cd "${ADIT_BUILD_DIR:-build}"
# No run keeps results beside the bundled examples (MODEL.results/, see
# docs/kept-results.md): parallel tests would share those folders. The
# kept-results tests turn it on for their own copies.
export ADIT_KEPT_RESULTS=off
ctest --output-on-failure --timeout 900 -j "$(nproc)"
