#!/usr/bin/env bash
# Run a command on a copy of the committed tree inside a bare Debian 12 root (debootstrap
# minbase: nothing installed but what the command installs itself), as a new user's machine would.
# It catches what a development or CI machine hides because it happens to have a package already.
#
#   scripts/fresh-root.sh 'COMMAND'          e.g. scripts/fresh-root.sh 'scripts/test.sh'
#   scripts/fresh-root.sh --check            the CI stage: the README test command's install and
#                                            configure steps, then the tools the tests run
#
# The root is made fresh for every call (about 40 s) in $FRESH_ROOT (default a temporary folder),
# with this machine's apt sources and local CA certificates (the package registries may be reached
# through them) and `git archive HEAD` (or $FRESH_REF) of this repository in /work/repo. Needs root (chroot, bind
# mounts) and installs debootstrap on the host when it is missing. Exit status: the command's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ "$(id -u)" = 0 ] || { echo "fresh-root: needs root (debootstrap, chroot)" >&2; exit 2; }
[ $# -eq 1 ] || { echo "usage: scripts/fresh-root.sh 'COMMAND' | --check" >&2; exit 2; }

cmd=$1
if [ "$cmd" = --check ]; then
  # deps.sh, then every configure the project documents (Release with tests and benchmarks, as
  # scripts/test.sh and bench/run.sh do; the clang fuzz build of scripts/fuzz.sh; the sanitizer
  # build of scripts/sanitize.sh), each required to find every optional part it builds in CI
  # (Python module, viewer bundle); then the programs the tests and scripts call at run time.
  cmd='set -e
scripts/deps.sh > /tmp/deps.log 2>&1 || { tail -n 30 /tmp/deps.log; echo "fresh-root: scripts/deps.sh failed"; exit 1; }
cmake -S . -B /tmp/b-release -G Ninja -DCMAKE_BUILD_TYPE=Release -DFUZZYFORCE_BUILD_TESTS=ON -DFUZZYFORCE_BUILD_BENCH=ON > /tmp/configure.log 2>&1 || { tail -n 30 /tmp/configure.log; exit 1; }
grep -q "^FUZZYFORCE_PYTHON:BOOL=ON" /tmp/b-release/CMakeCache.txt || { echo "fresh-root: the Python module is off (pybind11 or python3-dev missing)"; grep -i python /tmp/configure.log; exit 1; }
grep -q "viewer: node/npm not found" /tmp/configure.log && { echo "fresh-root: the viewer bundle is off (node or npm missing)"; exit 1; }
grep "^-- bench: .* not found" /tmp/configure.log && { echo "fresh-root: a benchmark peer is left out (its package is missing)"; exit 1; }
CC=clang CXX=clang++ cmake -S . -B /tmp/b-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZYFORCE_BUILD_FUZZ=ON -DFUZZYFORCE_BUILD_TESTS=OFF > /tmp/configure-fuzz.log 2>&1 || { tail -n 30 /tmp/configure-fuzz.log; exit 1; }
CC=clang CXX=clang++ cmake -S . -B /tmp/b-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZYFORCE_SANITIZE=ON -DFUZZYFORCE_BUILD_TESTS=ON -DFUZZYFORCE_TEST_OPT=-O1 > /tmp/configure-asan.log 2>&1 || { tail -n 30 /tmp/configure-asan.log; exit 1; }
for tool in gnuplot valgrind node npm clang++ ninja; do
  command -v "$tool" > /dev/null || { echo "fresh-root: $tool not installed by scripts/deps.sh"; exit 1; }
done
/usr/bin/python3 -c "import numpy, pytest, matplotlib" || { echo "fresh-root: a Python package the tests import is missing"; exit 1; }
echo "fresh-root: deps.sh and every configure pass on a bare Debian 12"'
fi

command -v debootstrap > /dev/null || {
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap > /dev/null
}
root=${FRESH_ROOT:-$(mktemp -d /tmp/ff-fresh-root.XXXXXX)}
mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[i]}" 2> /dev/null || umount -l "${mounted[i]}" 2> /dev/null || true
  done
  # never remove the root while anything is still mounted in it (a bind mount of the host's /dev)
  if grep -q " $root/" /proc/mounts; then
    echo "fresh-root: $root still has mounts; left in place" >&2
  elif [ -z "${FRESH_KEEP:-}" ]; then
    rm -rf "$root"
  fi
  return 0
}
trap cleanup EXIT
mirror=$(sed -n 's/^URIs: //p' /etc/apt/sources.list.d/debian.sources 2> /dev/null | head -n 1)
mirror=${mirror:-$(awk '/^deb /{print $2; exit}' /etc/apt/sources.list 2> /dev/null)}
mirror=${mirror:-http://deb.debian.org/debian}
# the packages this machine has downloaded already (its apt cache) serve the root too: the same
# files apt would fetch, so the check is the same, only faster; a root's own downloads stay in it
cache=/var/cache/apt/archives
if ! debootstrap --variant=minbase --cache-dir="$cache" bookworm "$root" "$mirror" \
    > "$root.debootstrap.log" 2>&1; then
  echo "fresh-root: debootstrap failed:" >&2; tail -n 5 "$root.debootstrap.log" >&2; exit 2
fi
rm -f "$root.debootstrap.log"
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/"
  rm -f "$root/etc/apt/sources.list"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf" 2> /dev/null || true
cp -al "$cache"/*.deb "$root$cache/" 2> /dev/null || true
# a throw-away root: dpkg need not sync every file it unpacks
echo force-unsafe-io > "$root/etc/dpkg/dpkg.cfg.d/fresh-root-unsafe-io"
mkdir -p "$root/usr/local/share/ca-certificates"
cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/" 2> /dev/null || true
mkdir -p "$root/work/repo"
git archive --format=tar "${FRESH_REF:-HEAD}" | tar -x -C "$root/work/repo"
for m in proc sys dev dev/pts; do
  mount --bind "/$m" "$root/$m"
  mounted+=("$root/$m")
done
start=$(date +%s)
status=0
chroot "$root" /bin/bash -c "cd /work/repo && $cmd" || status=$?
echo "fresh-root: exit $status after $(( $(date +%s) - start )) s in the bare root"
exit "$status"
