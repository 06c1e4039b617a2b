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
cmake --build "$BUILD_DIR" -j "$(nproc)" --target ff_bench ff_jitter fuzzyforce

BENCH_JSON="$BUILD_DIR/bench.json"
JITTER_JSON="$BUILD_DIR/jitter.json"
"$BUILD_DIR/bench/ff_bench" \
  --benchmark_repetitions="$REPETITIONS" \
  --benchmark_min_time="$MIN_TIME" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_out="$BENCH_JSON" \
  --benchmark_out_format=json
"$BUILD_DIR/bench/ff_jitter" "$JITTER_JSON"

# a sweep of SWEEP_RUNS paper runs (SWEEP_DURATION s each) on 1 and on 2 jobs, wall time of
# each, for the parallel speed-up row
SWEEP_RUNS="${SWEEP_RUNS:-1000}"
SWEEP_DURATION="${SWEEP_DURATION:-0.5}"
sweep_dir="$(mktemp -d)"
cat > "$sweep_dir/sweep.yaml" <<EOF
base: $PWD/scenarios/huang2003-fuzzy.yaml
set: {simulation.duration: $SWEEP_DURATION, metrics.from: 0.0}
axes:
  - {key: contact.stiffness, log_range: [3.0e3, 3.0e5, $SWEEP_RUNS]}
EOF
sweep_load="$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' ',')"
sweep_wall() {  # wall seconds of the sweep on $1 jobs
  local t0 t1
  rm -rf "$sweep_dir/out"
  t0="$(date +%s.%N)"
  "$BUILD_DIR/fuzzyforce" sweep "$sweep_dir/sweep.yaml" --out "$sweep_dir/out" --jobs "$1" \
    --no-plot > /dev/null 2>&1
  t1="$(date +%s.%N)"
  awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}
sweep_j1="$(sweep_wall 1)"
sweep_j2="$(sweep_wall 2)"
printf 'runs=%s duration=%s jobs1=%s jobs2=%s load=%s\n' "$SWEEP_RUNS" "$SWEEP_DURATION" \
  "$sweep_j1" "$sweep_j2" "$sweep_load" > "$BUILD_DIR/sweep_jobs.txt"
rm -rf "$sweep_dir"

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
