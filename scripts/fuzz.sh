#!/usr/bin/env bash
# Fuzz every file reader with libFuzzer for a bounded TOTAL time (default 60 s): half of it the
# scenario loader (fuzz/scenario_fuzz.cpp), the other half split evenly over the URDF reader
# (urdf_fuzz: urdfdom and the chain building), the STL reader (stl_fuzz: binary and ASCII, and
# the mesh) and the heightfield CSV (heightfield_fuzz). Each is seeded from the shipped files and
# its kept regressions. A crash input is copied to tests/fuzz_regressions/ (the scenario's) or its
# subfolder (urdf/, stl/, heightfield/), which the test suite replays, and the script fails.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_BUDGET="${1:-60}"
# the targets build only the layers their readers need (fuzz/CMakeLists.txt); line tables only
# (a crash's stack trace keeps its file and line, the build skips the full debug information)
BUILD_DIR="${BUILD_DIR:-build-fuzz}"
CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  -DFUZZYFORCE_BUILD_FUZZ=ON -DFUZZYFORCE_BUILD_TESTS=OFF > /dev/null
cmake --build "$BUILD_DIR" --target scenario_fuzz urdf_fuzz stl_fuzz heightfield_fuzz -j "$(nproc)"

scenario_budget=$((SECONDS_BUDGET / 2))
reader_budget=$(((SECONDS_BUDGET - scenario_budget) / 3))
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0

# fuzz TARGET SECONDS KEEP_DIR SEED_DIR: run one target on a copy of its seeds
fuzz() {
  local target=$1 seconds=$2 keep=$3 seeds=$4
  local artifacts="$work/$target-artifacts"
  mkdir -p "$artifacts"
  [ "$seconds" -ge 1 ] || return 0
  "$BUILD_DIR/fuzz/$target" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" "$seeds" || status=1
  if ls "$artifacts"/* > /dev/null 2>&1; then
    mkdir -p "$keep"
    cp "$artifacts"/* "$keep"/
    echo "fuzz: $target: crash inputs kept in $keep/"
    status=1
  fi
}

mkdir -p "$work/scenario" "$work/urdf" "$work/stl" "$work/heightfield"
cp scenarios/*.yaml "$work/scenario/"
find tests/fuzz_regressions -maxdepth 1 -type f ! -name README.md -exec cp {} "$work/scenario/" \;
# a URDF seed is "BASE TIP" on its first line, then the file
urdf_seed() { { echo "$2 $3"; cat "$1"; } > "$work/urdf/$(basename "$(dirname "$1")")-$(basename "$1")"; }
urdf_seed robots/planar_2link.urdf base tool
urdf_seed robots/ur5e.urdf base_link tool0
urdf_seed robots/panda.urdf panda_link0 panda_link8
urdf_seed tests/data/vendors/panda/panda.urdf panda_link0 panda_link8
urdf_seed tests/data/vendors/ur5/ur5_robot.urdf base_link tool0
urdf_seed tests/data/vendors/iiwa14/iiwa14.urdf iiwa_link_0 iiwa_link_ee
urdf_seed tests/data/vendors/gen3/gen3.urdf base_link end_effector_link
cp workpieces/*.stl "$work/stl/"
cp workpieces/*.csv "$work/heightfield/"
for sub in urdf stl heightfield; do
  cp tests/fuzz_regressions/"$sub"/* "$work/$sub/" 2>/dev/null || true
done

fuzz scenario_fuzz "$scenario_budget" tests/fuzz_regressions "$work/scenario"
fuzz urdf_fuzz "$reader_budget" tests/fuzz_regressions/urdf "$work/urdf"
fuzz stl_fuzz "$reader_budget" tests/fuzz_regressions/stl "$work/stl"
fuzz heightfield_fuzz "$reader_budget" tests/fuzz_regressions/heightfield "$work/heightfield"
exit "$status"
