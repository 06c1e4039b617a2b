#!/usr/bin/env bash
# Regenerates docs/arena/tuned/TYPE.yaml: every controller type of the arena tuned by
# `fuzzyforce tune` (the same bounded search and cost for all; docs/arena/README.md) on the
# paper's scenario's tuning runs. Builds nothing: needs build/fuzzyforce (Release).
#   scripts/arena-tune.sh [BUDGET]      (default 48 evaluations per type)
set -euo pipefail
cd "$(dirname "$0")/.."
budget="${1:-48}"
bin=build/fuzzyforce
[ -x "$bin" ] || { echo "error: $bin not found; build it first (scripts/build.sh)" >&2; exit 1; }
mkdir -p docs/arena/tuned
for type in impedance fuzzy_unidirectional fuzzy_rule_set_1 force_pi impedance_force_tracking \
            admittance hybrid parallel unidirectional; do
  "$bin" tune scenarios/huang2003-fuzzy.yaml --controller "$type" --budget "$budget" --seed 1 \
    --out "docs/arena/tuned/$type.yaml"
done
