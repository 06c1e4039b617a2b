#!/usr/bin/env bash
# Install, build (Release) and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
