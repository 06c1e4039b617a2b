#!/usr/bin/env bash
# CI check of the arena: builds nothing; runs `build/fuzzyforce arena --quick` into a temporary
# folder and checks that arena.csv, arena.json, arena.md and the figures exist and parse
# (every row complete, every cell ok, the JSON valid and with one entry per row).
#   scripts/arena-quick.sh [BINARY]     (default build/fuzzyforce)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/fuzzyforce}"
[ -x "$bin" ] || { echo "error: $bin not found; build it first" >&2; exit 1; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
start=$(date +%s)
# from another working folder, output not a terminal: the released tuned gains are still found
# (no entry falls back to its defaults) and the one-line summary is printed
bin="$(realpath "$bin")"
(cd "$out" && "$bin" arena --quick --out arena --jobs 2 > stdout.txt 2> stderr.txt) ||
  { cat "$out/stderr.txt" >&2; exit 1; }
if grep -q "no tuned gains" "$out/stderr.txt"; then
  echo "error: arena --quick from $out: an entry fell back to its defaults:" >&2
  cat "$out/stderr.txt" >&2
  exit 1
fi
grep -q "^arena: [0-9]* cells" "$out/stdout.txt" ||
  { echo "error: arena --quick: no summary line on stdout" >&2; exit 1; }
for f in arena.csv arena.json arena.md margin_paper_ideal.png margin_paper_realistic.png \
         approach_paper_realistic_rigid_unilateral.png; do
  [ -s "$out/arena/$f" ] || { echo "error: arena --quick: $f missing or empty" >&2; exit 1; }
done
python3 - "$out/arena" <<'PY'
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/arena.csv")))
assert len(rows) > 0, "arena.csv: no rows"
for r in rows:
    assert None not in r.values() and None not in r, f"arena.csv: row {r.get('index')} incomplete"
    assert r["status"] == "ok", f"arena.csv: cell {r['index']} failed: {r['failure']}"
    float(r["margin_N"]); float(r["rms_force_error_N"])
j = json.load(open(f"{d}/arena.json"))
assert len(j["cells"]) == len(rows), "arena.json: cells differ from arena.csv"
assert j["ratios"] and j["ranking"], "arena.json: no ratios or ranking"
md = open(f"{d}/arena.md").read()
assert "## Ranking" in md and "| --- |" in md, "arena.md: no tables"
print(f"arena --quick: {len(rows)} cells ok")
PY
echo "arena --quick: $(( $(date +%s) - start )) s"
