#!/usr/bin/env bash
# Fuzz the scenario loader with libFuzzer for a bounded time (default 60 s), seeded from
# scenarios/ and the kept regressions. A crash input is copied to tests/fuzz_regressions/, which
# the test suite replays, and the script fails.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_BUDGET="${1:-60}"
# the target builds only the scenario layer and the layers below it; line tables only (a crash's
# stack trace keeps its file and line, the build skips the full debug information)
BUILD_DIR="${BUILD_DIR:-build-fuzz}"
CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  -DFUZZYFORCE_BUILD_FUZZ=ON -DFUZZYFORCE_BUILD_TESTS=OFF > /dev/null
cmake --build "$BUILD_DIR" --target scenario_fuzz -j "$(nproc)"
corpus="$(mktemp -d)"
artifacts="$(mktemp -d)"
cp scenarios/*.yaml "$corpus/"
cp tests/fuzz_regressions/* "$corpus/" 2>/dev/null || true
status=0
"$BUILD_DIR/fuzz/scenario_fuzz" -max_total_time="$SECONDS_BUDGET" -max_len=65536 -rss_limit_mb=2048 \
  -artifact_prefix="$artifacts/" "$corpus" || status=$?
if ls "$artifacts"/* > /dev/null 2>&1; then
  cp "$artifacts"/* tests/fuzz_regressions/
  echo "fuzz: crash inputs kept in tests/fuzz_regressions/"
  status=1
fi
rm -rf "$corpus" "$artifacts"
exit "$status"
