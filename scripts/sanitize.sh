#!/usr/bin/env bash
# Build and run the test suite under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer (clang++, -O2 as the Release build, with line tables only: stack
# traces keep their file and line, and the build skips the full debug information it never
# reads). clang rather than g++: the same instrumentation (-fsanitize=address,undefined, no
# recovery) compiles in about 60 % of g++'s CPU time (docs/ci.md), and the Release build of the
# tests stage keeps g++, so both compilers build and test every source.
# The library (src/) is compiled at -O2 like that; the test sources (tests/) at -O1
# (FUZZYFORCE_TEST_OPT): instrumented, the same tests, built in less CPU time (docs/ci.md). The
# sanitizer build's `all` is what ctest runs: the library, the test executables, the command
# line (with its study subcommands) and the viewer bundle the tests call.
# Not run here: the layer probes (compile-only checks of the include trees, run by the Release
# suite) and the Python tests (the module is not built under the sanitizers: an extension of an
# ASan build needs the runtime preloaded into python3).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-asan}"
CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  -DFUZZYFORCE_SANITIZE=ON -DFUZZYFORCE_BUILD_TESTS=ON -DFUZZYFORCE_TEST_OPT=-O1 > /dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -E '^layers\.'
