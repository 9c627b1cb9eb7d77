#!/usr/bin/env bash
# Runs the whole test suite: every test of the Release build in build/ (the C++ tests, the Python
# package's, and a consumer project built against a fresh install), then the C++ tests built
# with AddressSanitizer and UndefinedBehaviorSanitizer (Debug) in build-sanitize/, then the engine's
# tests and the threaded scene tests built with ThreadSanitizer in build-tsan/.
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

echo "== ThreadSanitizer tests (build-tsan/)"
# Against a oneTBB built with the sanitizer (tools/build-onetbb-tsan.sh; GCC's OpenMP runtime is
# told its order by engine/openmp_tsan_order.cpp). A reported race stops the test program and fails
# it. The engine's tests run both thread runtimes on up to 4 threads (Determinism.*); then the scene
# tests that exercise the engine's parts threaded (walls, the slot floor and its deletions, the driven
# band and frozen ring of a wedge, a pour's insertions, a resumed run) on 2 threads. docs/reliability.md
# gives what the whole scene suite gave on each runtime (by hand: `cmake --build build-tsan`, then the
# same ctest without GTEST_FILTER).
tbb_dir=$(tools/build-onetbb-tsan.sh)
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DSFRDEM_TSAN=ON -DSFRDEM_BUILD_BENCH=OFF -DTBB_DIR="$tbb_dir" > /dev/null
cmake --build build-tsan -j "$jobs" --target sfrdem_engine_tests sfrdem_scenarios_tests
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
ctest --test-dir build-tsan --output-on-failure -R '^engine$' --timeout 1500
scene_tests() {  # runtime, filter
  echo "-- scene tests on 2 threads of $1"
  GTEST_FILTER="$2" SFRDEM_TEST_THREADS=2 SFRDEM_TEST_RUNTIME=$1 \
    ctest --test-dir build-tsan --output-on-failure -R '^scenarios$' --timeout 1500
}
scene_tests tbb "BoxScene.*:CouettePour.*:CouetteShortWindow.*:SiloShortWindow.*:SceneRun.*-BoxScene.ARotatingDrum*"
# OpenMP's colour phases order the blocks more strictly than the task graph does, and a scene's walls,
# drives and insertions run inside the same block tasks under both: the box scenes and the pour there.
scene_tests openmp "BoxScene.*:CouettePour.*:SceneRun.*-BoxScene.ARotatingDrum*"
