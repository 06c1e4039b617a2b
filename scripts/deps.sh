#!/usr/bin/env bash
# Install every Debian 12 package fuzzyforce needs to build, test, benchmark and plot.
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfuzzylite-dev libmujoco-dev libqhull-dev liborocos-kdl-dev libtbb-dev libboost-dev
  liburdfdom-dev libkdl-parser-dev
  gnuplot-nox clang libclang-rt-14-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  valgrind
)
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
# the browser test (scripts/browser-test.sh) installs chromium itself when it is missing
