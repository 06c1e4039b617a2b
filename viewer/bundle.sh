#!/usr/bin/env bash
# Build step of the viewer bundle (called by CMake): `npm ci` of viewer/package-lock.json into
# WORK (only when the lockfile changed), then esbuild through viewer/build.mjs into OUT.
#   viewer/bundle.sh WORK OUT
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1 out=$2
mkdir -p "$work"
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
fi
node "$here/build.mjs" "$out" "$work/node_modules"
