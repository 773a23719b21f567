#!/usr/bin/env bash
# Installs what is needed, builds (Release) and runs all tests with ctest. Tests that need
# a display run under Xvfb (xvfb-run), so no display is needed here.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
cd "${TRIACT_BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)"
