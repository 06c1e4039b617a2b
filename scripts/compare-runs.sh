#!/usr/bin/env bash
# Compare two fuzzyforce binaries run for run: every shipped scenario under every contact model
# and the realistic sensing variants, timeseries.csv byte for byte and metrics.json without the
# wall time. For refactors that must not change a number (prints one line per differing run).
#   scripts/compare-runs.sh OLD_BINARY NEW_BINARY [DURATION_S]
# COMPARE_SCENARIOS="scenarios/huang2003-*.yaml ..." limits the scenarios (e.g. to those the old
# binary can read).
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2 duration=${3:-3.0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
contacts=(
  ""
  "contact={model: hunt_crossley, stiffness: 1.0e5, exponent: 1.5, damping: 0.2}"
  "contact={model: rigid_bilateral}"
  "contact={model: rigid_unilateral}"
  "contact={model: rigid_unilateral, restitution: 0.5}"
)
sensing=(
  ""
  "sensor.force_noise=0.5"
  "sensor.force_delay=1.0e-3"
  "simulation.control_period=1.0e-3"
  "sensor.force_cutoff=100"
  "controller.normal=measured_force"
  "simulation.integrator=semi_implicit_euler"
)
runs=0 differ=0 refused=0
for sc in ${COMPARE_SCENARIOS:-scenarios/*.yaml}; do
  for c in "${contacts[@]}"; do
    for s in "${sensing[@]}"; do
      args=(--set "simulation.duration=$duration")
      [ -n "$c" ] && args+=(--set "$c")
      [ -n "$s" ] && args+=(--set "$s")
      runs=$((runs + 1))
      for side in old new; do
        bin=$old; [ $side = new ] && bin=$new
        rm -rf "$work/$side"
        rc=0
        "$bin" run "$sc" "${args[@]}" --out "$work/$side" > /dev/null 2> "$work/$side.err" || rc=$?
        echo "$rc" > "$work/$side.rc"
        [ -f "$work/$side/metrics.json" ] && grep -v wall_time_s "$work/$side/metrics.json" > "$work/$side.metrics" || echo missing > "$work/$side.metrics"
      done
      # a run both binaries refuse before it starts (no timeseries.csv on either side) is the same
      # when the exit code and the error line are
      if [ ! -e "$work/old/timeseries.csv" ] && [ ! -e "$work/new/timeseries.csv" ]; then
        if cmp -s "$work/old.rc" "$work/new.rc" && cmp -s "$work/old.err" "$work/new.err"; then
          refused=$((refused + 1))
          continue
        fi
        differ=$((differ + 1))
        echo "differs (refused): $sc ${args[*]}"
        continue
      fi
      # keys the new binary added are not compared (every key of the old one is, exactly)
      if ! cmp -s "$work/old/timeseries.csv" "$work/new/timeseries.csv" ||
         ! python3 -c 'import json,sys
try:
    o, n = (json.load(open(f)) for f in sys.argv[1:3])
except Exception:
    sys.exit(0 if open(sys.argv[1]).read() == open(sys.argv[2]).read() else 1)
sys.exit(0 if all(k in n and n[k] == o[k] for k in o if k != "wall_time_s") else 1)' \
           "$work/old.metrics" "$work/new.metrics"; then
        differ=$((differ + 1))
        echo "differs: $sc ${args[*]}"
      fi
    done
  done
done
echo "compare-runs: $runs runs, $differ differ ($refused refused alike by both binaries)"
[ "$differ" = 0 ]
