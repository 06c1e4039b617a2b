#!/usr/bin/env bash
# Install every Debian 12 package fuzzyforce needs to configure, build, test, benchmark and plot,
# on a bare Debian 12 (checked in CI by scripts/fresh-root.sh --check on a debootstrap minbase root).
#   scripts/deps.sh             the build, the test suite (C++ and pytest), the benchmarks, the
#                               figures, the perf guard, the sanitizer and fuzz builds
#   scripts/deps.sh --browser   and Chromium for scripts/browser-test.sh
#   scripts/deps.sh --slurm     and Slurm + munge for scripts/slurm-test.sh
# Every package is listed for what the project uses it for, also when another package happens to
# pull it in today.
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  # the tool chain: compilers and make (build-essential), CMake + Ninja (scripts/build.sh), git
  # (scripts/fresh-root.sh copies the committed tree with `git archive`)
  build-essential cmake ninja-build git
  # pkg-config: fuzzylite has only a .pc file (tests/fuzzy/extra.cmake, bench/)
  pkg-config
  # the library's own dependencies (CMakeLists.txt's find_package): linear algebra, scenarios,
  # command line, formatting, parallel sweeps, Boost.Odeint (the reproduction's adaptive reference)
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev libtbb-dev libboost-dev
  # URDF arms: urdfdom and its console_bridge (both find_package'd directly), urdfdom's headers
  # (urdf_model/model.h, found by tests/model/extra.cmake)
  liburdfdom-dev libconsole-bridge-dev liburdfdom-headers-dev
  # the MuJoCo plant (plant.engine: mujoco, find_package'd directly): MuJoCo with qhull and
  # OpenGL's headers (Debian's mujocoConfig.cmake calls find_dependency(OpenGL) and reports
  # MuJoCo as not found without them; libmujoco-dev does not depend on them), tinyxml2 to edit
  # its XML
  libmujoco-dev libqhull-dev libgl-dev libtinyxml2-dev
  # the test suite and the benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # independent oracles of the tests and peers of the benchmarks: fuzzylite (fuzzy layer), KDL and
  # kdl_parser with tinyxml's header (dynamics, URDF chains); MuJoCo (dynamics, URDF import) is
  # above, a dependency of the library itself
  libfuzzylite-dev liborocos-kdl-dev libkdl-parser-dev libtinyxml-dev
  # figures (pngcairo and svg terminals, no display)
  gnuplot-nox
  # the libFuzzer build (scripts/fuzz.sh) and LeakSanitizer's clang runtime
  clang libclang-rt-14-dev
  # the Python module (pybind11) and its tests and examples; /usr/bin/python3 also runs the
  # scripts' checks (arena-quick.sh, bench/make_report.py)
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  # instruction counts of the perf guard (scripts/perf-guard.sh)
  valgrind
  # the viewer bundle's `npm ci` fetches from the npm registry over HTTPS
  ca-certificates
)
for arg in "$@"; do
  case "$arg" in
    # headless Chromium for the HTML pages' test
    --browser) PACKAGES+=(chromium) ;;
    # a real single-node Slurm cluster and its authentication daemon
    --slurm) PACKAGES+=(slurm-wlm munge) ;;
    *) echo "scripts/deps.sh: unknown option '$arg' (expected --browser or --slurm)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# the HTML viewer's JavaScript is bundled at build time with node + npm (viewer/): install Debian's
# only when neither is there (a NodeSource nodejs bundles its own npm, and Debian's npm package
# conflicts with it)
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  node_missing=()
  command -v node > /dev/null || node_missing+=(nodejs)
  command -v npm > /dev/null || node_missing+=(npm)
  echo "installing: ${node_missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${node_missing[@]}"
fi
