#!/usr/bin/env bash
# Install, build (Release) and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=ON -DFUZZYFORCE_TEST_OPT=-O1
ctest --test-dir build --output-on-failure -j "$(nproc)"
