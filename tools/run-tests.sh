#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cd "${ADIT_BUILD_DIR:-build}"
ctest --output-on-failure --timeout 900 -j "$(nproc)"
