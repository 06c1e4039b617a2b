#!/usr/bin/env bash
# Regenerate docs/robustness.md from real runs (Release build).
set -euo pipefail
cd "$(dirname "$0")/.."
export BUILD_DIR="${BUILD_DIR:-build-release}"
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=OFF > /dev/null
"$BUILD_DIR"/fuzzyforce robustness --out docs/robustness.md
