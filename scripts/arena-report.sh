#!/usr/bin/env bash
# The released arena: builds fuzzyforce (Release) and runs the full `fuzzyforce arena` into
# docs/arena/ (arena.md, arena.csv, arena.json, the figures). The tuned gains it uses are
# docs/arena/tuned/TYPE.yaml (scripts/arena-tune.sh regenerates them). Resumable: rerun after
# an interruption and the cells already in docs/arena/cells/ are kept.
#   scripts/arena-report.sh [--jobs N]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=0
if [ "${1:-}" = "--jobs" ]; then jobs="${2:?--jobs needs a number}"; fi
if [ ! -d build ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
ninja -C build fuzzyforce
start=$(date +%s)
build/fuzzyforce arena --out docs/arena --jobs "$jobs"
echo "arena: $(( $(date +%s) - start )) s"
