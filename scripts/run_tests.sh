#!/usr/bin/env bash
# Set up, build and run the default test suite (everything but the 'long' label).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-chromium  # chromium: the headless check of hbm post's report
scripts/build.sh
ctest --test-dir "${HBM_BUILD_DIR:-build}" -LE long --output-on-failure -j "$(nproc)"
