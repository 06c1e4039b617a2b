#!/usr/bin/env bash
# The HTML pages in a real browser (docs/viewer.md): headless Chromium (Debian's, installed here
# when missing) driven by puppeteer-core (viewer/package-lock.json) opens the viewer page of the
# paper's fuzzy run, of the four shipped 3-D runs (shortened), of a 100 s run at
# dt = 1e-4 (load time), the report.html of a short reproduce, and the sweep.html of a small
# margin sweep (written by `sweep`, and by `merge` from two shards); viewer/browser-test.mjs
# checks them. Screenshots go to out/browser/; --update-screenshot (or UPDATE_SCREENSHOT=1 in the
# environment: exported, `export UPDATE_SCREENSHOT=1` or `UPDATE_SCREENSHOT=1 scripts/...`, not a
# plain shell variable) also refreshes docs/viewer-screenshot.png, the README's. The line
# "screenshot ..." says whether its bytes changed: the page draws the same pixels every time, so
# an unchanged page rewrites the file byte for byte and git shows no change.
#   scripts/browser-test.sh [--update-screenshot]   (BUILD_DIR=build by default, with the bundle)
set -euo pipefail
cd "$(dirname "$0")/.."
update_screenshot="${UPDATE_SCREENSHOT:-0}"
for arg in "$@"; do
  case "$arg" in
    --update-screenshot) update_screenshot=1 ;;
    *) echo "usage: scripts/browser-test.sh [--update-screenshot]"; exit 2 ;;
  esac
done
BUILD_DIR="${BUILD_DIR:-build}"
bin="$BUILD_DIR/fuzzyforce"
modules="$BUILD_DIR/viewer/npm/node_modules"
out=out/browser
start=$(date +%s)

if ! command -v chromium > /dev/null; then
  echo "installing chromium"
  scripts/deps.sh --browser > /dev/null
fi
start=$(date +%s)  # the install is not part of the measured time
[ -x "$bin" ] || { echo "error: $bin missing: build first (scripts/build.sh)"; exit 1; }
[ -d "$modules/puppeteer-core" ] || { echo "error: $modules/puppeteer-core missing: build the viewer bundle (ninja -C $BUILD_DIR ff_viewer_bundle)"; exit 1; }
# the pages inline the built bundle: a bundle older than viewer/src would test old code
bundle="$BUILD_DIR/viewer/fuzzyforce-viewer.js"
stale=$(find viewer/src viewer/package-lock.json -newer "$bundle" -type f 2> /dev/null | head -1)
[ -f "$bundle" ] && [ -z "$stale" ] || { echo "error: $bundle missing or older than ${stale:-viewer/src}: rebuild it (ninja -C $BUILD_DIR ff_viewer_bundle)"; exit 1; }

rm -rf "$out"
mkdir -p "$out/scenarios"
# the paper's fuzzy run as shipped
"$bin" run scenarios/huang2003-fuzzy.yaml --out "$out/paper" > /dev/null
"$bin" view "$out/paper" --out "$out/paper.html"
# the four shipped 3-D scenarios cut to 3 s, past the pulse at t = 2 s (their pages measured: the
# workpiece's share of the canvas, the path's pixels, the floor), two at a time beside the rest
three_d() {
  "$bin" run scenarios/$1.yaml --set simulation.duration=3 --out "$out/$1" > /dev/null
  "$bin" view "$out/$1" --out "$out/$1.html" > /dev/null
}
(three_d panda-plane-circle && three_d ur5e-sphere-polish && three_d panda-heightfield-raster) &
three_d_jobs=$!
three_d ur5e-mesh-contour
# a long run: 100 s at dt = 1e-4, a sample every step (1e6 rows); only its load time is reported
"$bin" run scenarios/huang2003-fuzzy.yaml --set simulation.duration=100 --set output.sample_period=1.0e-4 \
  --out "$out/long" > /dev/null
"$bin" view "$out/long" --out "$out/long.html"
rm -f "$out/long/timeseries.csv"
wait "$three_d_jobs"
# a short reproduce (2.5 s runs: the pulse at 2 s and the margins, fewer seconds each)
for f in impedance fuzzy; do
  sed 's/^  duration: 10.0/  duration: 2.5/' scenarios/huang2003-$f.yaml > "$out/scenarios/huang2003-$f.yaml"
done
"$bin" reproduce huang2003 --scenarios "$out/scenarios" --out "$out/reproduce" --no-figures --no-real-arms > /dev/null
report_view=$(ls "$out"/reproduce/runs/*/view.html | head -1)
# a small margin sweep: 2 controllers x 3 stiffnesses, the pulse magnitude that opens the contact
# bisected to 4 N (6 rows, 36 runs of 2.3 s); sweep.html once from `sweep`, once from `merge`
cat > "$out/sweep-margin.yaml" <<YAML
base: $PWD/scenarios/huang2003-fuzzy.yaml
set: {simulation.duration: 2.3}
axes:
  - key: controller.type
    values: [impedance, fuzzy_unidirectional]
    with: {impedance: {base: $PWD/scenarios/huang2003-impedance.yaml}}
  - {key: contact.stiffness, log_range: [1.0e3, 1.0e5, 3]}
  - key: disturbances[0].magnitude
    bisect: {low: 0.0, high: 64.0, tolerance: 4.0, until: "separations > 0"}
YAML
"$bin" sweep "$out/sweep-margin.yaml" --out "$out/sweep" --no-plot > /dev/null
for k in 0 1; do
  "$bin" sweep "$out/sweep-margin.yaml" --out "$out/sweep-shard$k" --shard $k/2 --no-plot > /dev/null
done
"$bin" merge "$out/sweep-merged" "$out/sweep-shard0" "$out/sweep-shard1" --no-plot > /dev/null

shot=""
if [ "$update_screenshot" = 1 ]; then
  shot=docs/viewer-screenshot.png
  echo "refreshing $shot"
fi
cat > "$out/paper.json" <<JSON
{"name": "paper", "file": "$out/paper.html", "kind": "run", "dof": 2,
 "screenshot": "${shot:-$out/paper-viewport.png}", "screenshot_frame": 0.2045}
JSON
# the thresholds of the 3-D pages: docs/viewer.md "How it is tested" has the measurements
# (every check on the Panda's page; on the others only the 3-D measurements: QUICK = true)
scene3d() {  # NAME DOF QUICK
  cat > "$out/$1.json" <<JSON
{"name": "$1", "file": "$out/$1.html", "kind": "run", "dof": $2, "scene3d": true, "quick": $3,
 "min_workpiece_share": 0.30, "min_path_pixels": 400}
JSON
}
scene3d panda-plane-circle 7 false
scene3d ur5e-sphere-polish 6 true
scene3d panda-heightfield-raster 7 true
scene3d ur5e-mesh-contour 6 true

cat > "$out/long.json" <<JSON
{"name": "long", "file": "$out/long.html", "kind": "run", "dof": 2}
JSON
cat > "$out/report.json" <<JSON
{"name": "report", "file": "$out/reproduce/report.html", "kind": "report", "expect_plots": 3}
JSON
cat > "$out/report-run.json" <<JSON
{"name": "report-run", "file": "$report_view", "kind": "run", "dof": 2}
JSON
for s in sweep sweep-merged; do
  cat > "$out/$s.json" <<JSON
{"name": "$s", "file": "$out/$s/sweep.html", "kind": "sweep", "expect_plots": 1, "expect_series": [2],
 "sort_column": "contact.stiffness"}
JSON
done
node viewer/browser-test.mjs "$modules" "$out" "$out"/paper.json "$out"/panda-plane-circle.json \
  "$out"/ur5e-sphere-polish.json "$out"/panda-heightfield-raster.json "$out"/ur5e-mesh-contour.json \
  "$out"/long.json \
  "$out"/report.json "$out"/report-run.json "$out"/sweep.json "$out"/sweep-merged.json
echo "browser-test: $(( $(date +%s) - start )) s; screenshots in $out/"
