#!/usr/bin/env bash
# Regenerate the committed copy of the reproduction report (docs/huang2003/) from a Release build.
set -euo pipefail
cd "$(dirname "$0")/.."
export BUILD_DIR="${BUILD_DIR:-build-release}"
scripts/build.sh -DFUZZYFORCE_BUILD_TESTS=OFF
tmp="$(mktemp -d)"
"$BUILD_DIR"/fuzzyforce reproduce huang2003 --out "$tmp"
rm -rf docs/huang2003
mkdir -p docs/huang2003
# only the pages (report.md, report.html: its links to the runs' viewer pages work in the output
# folder of reproduce only) and the PNGs: runs/ (about 200 MB of CSV) and the SVGs (about 4.5 MB) stay out of
# the repository; report.md says so and how to get them
cp "$tmp"/report.md "$tmp"/report.html "$tmp"/*.png docs/huang2003/
rm -rf "$tmp"
echo "wrote docs/huang2003/"
