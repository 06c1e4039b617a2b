#!/usr/bin/env bash
# Build the benchmarks (Release, build-bench/), run every one of them and write
# docs/performance.md from the results. Benchmarks never fail on timing: goals are reported.
#   BUILD_DIR    build directory (default build-bench)
#   REPETITIONS  repetitions of each micro-benchmark, randomly interleaved (default 15)
#   MIN_TIME     seconds per repetition (default 0.1)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-bench}"
REPETITIONS="${REPETITIONS:-15}"
MIN_TIME="${MIN_TIME:-0.1}"
PYTHON=/usr/bin/python3  # a pyenv python3 comes first on PATH; the report needs only the stdlib

cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DFUZZYFORCE_BUILD_BENCH=ON -DFUZZYFORCE_BUILD_TESTS=OFF
# only the benchmark targets (and the library they link), not the whole tree
cmake --build "$BUILD_DIR" -j "$(nproc)" --target ff_bench ff_jitter

BENCH_JSON="$BUILD_DIR/bench.json"
JITTER_JSON="$BUILD_DIR/jitter.json"
"$BUILD_DIR/bench/ff_bench" \
  --benchmark_repetitions="$REPETITIONS" \
  --benchmark_min_time="$MIN_TIME" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_out="$BENCH_JSON" \
  --benchmark_out_format=json
"$BUILD_DIR/bench/ff_jitter" "$JITTER_JSON"

# instruction counts of Simulator::step over the 10 s scenario (load-independent, unlike times);
# optional: skipped without valgrind
PROFILE_TXT="$BUILD_DIR/step_profile.txt"
rm -f "$PROFILE_TXT"
if command -v valgrind > /dev/null && command -v callgrind_annotate > /dev/null; then
  valgrind --tool=callgrind --callgrind-out-file="$BUILD_DIR/step.callgrind" \
    --toggle-collect='fuzzyforce::Simulator::step*' \
    "$BUILD_DIR/bench/ff_bench" --benchmark_filter='BM_RunScenarioOnce/10/' > /dev/null 2>&1
  callgrind_annotate --inclusive=yes --threshold=100 "$BUILD_DIR/step.callgrind" > "$PROFILE_TXT"
fi

"$PYTHON" bench/make_report.py \
  --build "$BUILD_DIR" \
  --bench-json "$BENCH_JSON" \
  --jitter-json "$JITTER_JSON" \
  --notes bench/notes.md \
  --repetitions "$REPETITIONS" \
  --step-profile "$PROFILE_TXT" \
  --out docs/performance.md
