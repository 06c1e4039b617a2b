#!/usr/bin/env bash
# Regenerate the golden metrics of the shipped paper scenarios (after a deliberate change of
# behaviour; say why in the commit). Usage: tests/golden/update.sh [path/to/fuzzyforce]
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN="${1:-build/fuzzyforce}"
for c in impedance fuzzy; do
  tmp="$(mktemp -d)"
  "$BIN" run "scenarios/huang2003-$c.yaml" --out "$tmp" > /dev/null
  cp "$tmp/metrics.json" "tests/golden/huang2003-$c.metrics.json"
  rm -rf "$tmp"
done
