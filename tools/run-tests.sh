#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cd "${ADIT_BUILD_DIR:-build}"
# Every test runs with kept results off (tests/CMakeLists.txt), so none
# keeps results beside the bundled examples; the kept-results tests turn
# them on for their own copies.
ctest --output-on-failure --timeout 900 -j "$(nproc)"
