#!/usr/bin/env bash
# Regenerate docs/robustness.md from real runs (Release build).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=OFF > /dev/null
build/fuzzyforce robustness --out docs/robustness.md
