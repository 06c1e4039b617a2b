#!/usr/bin/env bash
# Configure and build fuzzyforce (Release) into build/ (or $BUILD_DIR); when the Python module
# is built, install it into python3's site-packages (/usr/local/lib/python3.X/dist-packages on
# Debian), so that `python3 -c "import fuzzyforce"` works from any folder (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$BUILD_DIR" -j "$(nproc)"
if grep -q '^FUZZYFORCE_PYTHON:BOOL=ON' "$BUILD_DIR/CMakeCache.txt"; then
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO cmake --install "$BUILD_DIR" --component python
fi
