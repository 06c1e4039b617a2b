#!/usr/bin/env bash
# Performance guard for CI: instructions per simulation step under callgrind, against the
# budgets kept in bench/perf-budget.txt (the measured count plus 10 %). Instruction counts do
# not depend on the load of the machine, so the guard is stable on a shared CI runner.
#
#   scripts/perf-guard.sh [--update]
#
# For each row of the budget file it runs `fuzzyforce run SCENARIO` for the row's duration under
# `valgrind --tool=callgrind --toggle-collect='fuzzyforce::Simulator::step()'`: only the
# instructions executed inside Simulator::step are counted, so scenario loading, the start-up
# solve and the metrics do not enter; the count is divided by the steps the run reports. It
# prints measured vs budget per row and exits 1 when a row is over its budget (2 when it cannot
# measure). --update rewrites the budgets as the measured count plus 10 % (after a deliberate
# change, to be committed with it).
#   BUILD_DIR  the Release build holding fuzzyforce (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build}"
bin="$BUILD_DIR/fuzzyforce"
budget_file=bench/perf-budget.txt
update=0
[ "${1:-}" = "--update" ] && update=1

command -v valgrind > /dev/null || { echo "perf-guard: valgrind not found" >&2; exit 2; }
[ -x "$bin" ] || { echo "perf-guard: $bin: no fuzzyforce binary (build it first)" >&2; exit 2; }
if [ -f "$BUILD_DIR/CMakeCache.txt" ] &&
   ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$BUILD_DIR/CMakeCache.txt"; then
  echo "perf-guard: $BUILD_DIR is not a Release build (budgets are Release counts)" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
out_rows=()
while IFS= read -r line; do
  case "$line" in ''|'#'*) out_rows+=("$line"); continue ;; esac
  read -r name scenario duration budget <<< "$line"
  log="$work/$name.log"
  if ! valgrind --tool=callgrind --callgrind-out-file="$work/$name.cg" \
      --toggle-collect='fuzzyforce::Simulator::step()' \
      "$bin" run "$scenario" --set "simulation.duration=$duration" --set metrics.from=0 \
      > "$log" 2> "$work/$name.err"; then
    echo "perf-guard: $name: the run failed:" >&2
    tail -n 5 "$work/$name.err" "$log" >&2
    exit 2
  fi
  steps="$(sed -nE '1s/.* ([0-9]+) steps in .*/\1/p' "$log")"
  total="$(sed -nE 's/^summary: ([0-9]+)$/\1/p' "$work/$name.cg")"
  if [ -z "$steps" ] || [ "$steps" -le 0 ] || [ -z "$total" ]; then
    echo "perf-guard: $name: could not read the step count or the instruction total" >&2
    exit 2
  fi
  per_step=$(( (total + steps / 2) / steps ))
  if [ "$update" = 1 ]; then
    budget=$(( (per_step * 11 + 9) / 10 ))
    out_rows+=("$name $scenario $duration $budget")
  fi
  verdict=ok
  if [ "$per_step" -gt "$budget" ]; then
    verdict="OVER BUDGET"
    failed=1
  fi
  printf '%-22s %6d steps  %8d instructions/step  budget %8d  (%+.1f%%)  %s\n' "$name" "$steps" \
    "$per_step" "$budget" "$(awk -v m="$per_step" -v b="$budget" 'BEGIN { print 100 * (m - b) / b }')" \
    "$verdict"
done < "$budget_file"

if [ "$update" = 1 ]; then
  printf '%s\n' "${out_rows[@]}" > "$budget_file"
  echo "perf-guard: wrote $budget_file (measured + 10 %)"
  exit 0
fi
if [ "$failed" = 1 ]; then
  echo "perf-guard: a step is over its instruction budget ($budget_file); if the slowdown is" \
       "deliberate, rerun with --update and commit the new budget" >&2
  exit 1
fi
echo "perf-guard: every step within its budget"
