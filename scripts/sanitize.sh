#!/usr/bin/env bash
# The sanitizer step of CI (issue 16): builds the project with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer (leak detection on) in
# ASAN_BUILD_DIR (default build-asan), with the libFuzzer targets, then runs
#   1. the unit tests (everything but the closed-loop scenario tests),
#   2. a few closed-loop scenario tests against the real SUMO,
#   3. the fuzz campaigns (scripts/fuzz.sh, FUZZ_SECONDS per target).
# Any sanitizer report fails the test that made it. Prints the wall time of
# each part.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ASAN_BUILD_DIR="${ASAN_BUILD_DIR:-$ROOT/build-asan}"

# The closed-loop scenario tests run under the sanitizers: one per kind of
# scene (cyclist, jaywalker, sudden stop in traffic, car entering, signalised
# turn in dense traffic, city with signals and stop signs), vehicles varied.
SCENARIO_TESTS='^(BicycleAdjacent\.hatchback|JaywalkNear\.sports|SuddenStopTraffic\.suv|CarEntering30mphBoth\.hatchback|Vehicles/DenseTurn\..*"sports"|Vehicles/City\..*"hatchback")$'

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

t0=$(date +%s)
echo "sanitize: building with clang, ASan + UBSan, fuzz targets ($ASAN_BUILD_DIR)"
cmake -S "$ROOT" -B "$ASAN_BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DAUTONOVI_SANITIZE=address,undefined -DAUTONOVI_FUZZ=ON -DAUTONOVI_BUILD_BENCHMARKS=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
cmake --build "$ASAN_BUILD_DIR" -j "$JOBS"
t1=$(date +%s)
echo "sanitize: build took $((t1 - t0)) s"

cd "$ASAN_BUILD_DIR"
echo "sanitize: unit tests and fuzz regressions under ASan + UBSan"
# Not here: the closed-loop tests (label scenario, a few of them below) and the
# corpus generation and runs (label corpus), the sweeps on a local Slurm (label
# slurm: daemons, not a unit test).
ctest --output-on-failure -j "$JOBS" --timeout 900 -LE '^(scenario|corpus|slurm)$'
t2=$(date +%s)
echo "sanitize: unit tests took $((t2 - t1)) s"

echo "sanitize: closed-loop scenario tests against SUMO under ASan + UBSan"
ctest --output-on-failure -j "$JOBS" --timeout 900 -L scenario -R "$SCENARIO_TESTS"
n=$(ctest -N -L scenario -R "$SCENARIO_TESTS" | grep -c 'Test *#' || true)
if [ "$n" -lt 6 ]; then
  echo "sanitize: expected 6 scenario tests, the pattern matched $n (were tests renamed?)"
  exit 1
fi
t3=$(date +%s)
echo "sanitize: $n scenario tests took $((t3 - t2)) s"

echo "sanitize: fuzz campaigns (${FUZZ_SECONDS:-60} s per target)"
"$ROOT/scripts/fuzz.sh" "$ASAN_BUILD_DIR"
t4=$(date +%s)
echo "sanitize: fuzzing took $((t4 - t3)) s; the whole sanitizer step $((t4 - t0)) s"
