#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build (Release), reproduce the paper.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=OFF
build/fuzzyforce reproduce huang2003 --out out/huang2003 --force
