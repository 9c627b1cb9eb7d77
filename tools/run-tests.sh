#!/usr/bin/env bash
# Runs the whole test suite: every test of the Release build in build/ (the C++ tests, the Python
# package's, and a consumer project built against a fresh install), then the C++ tests built
# with AddressSanitizer and UndefinedBehaviorSanitizer (Debug) in build-sanitize/.
# Run tools/setup.sh first (it installs the packages and makes build/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

echo "== Release tests (build/)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer tests (build-sanitize/)"
# Every test but the whole-scene runs and the kill -9 runs (those are ten times slower instrumented;
# the Release pass above runs them, and the engine, io, comparison and campaign code they use is
# covered here). The fuzz harness runs a quarter of its inputs here, each under both sanitizers.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DSFRDEM_SANITIZE=ON -DSFRDEM_BUILD_BENCH=OFF > /dev/null
cmake --build build-sanitize -j "$jobs"
GTEST_FILTER="-TinySilo.*:TinyCouette.*:Restart.*:KillResume.*:*EndToEnd*:BoxScene.ARotatingDrum*" SFRDEM_FUZZ_INPUTS=300 \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs" --timeout 1500
