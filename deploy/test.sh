#!/usr/bin/env bash
# Every test: install what is missing, build, run the whole suite with ctest; then the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer and under ThreadSanitizer.
# GRF_SANITIZERS=0 skips the sanitizer passes (for a quick local run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/setup.sh"
"$root/deploy/build.sh"
(cd "$root/build" && ctest --output-on-failure -j "$(nproc)" --timeout 600)

if [ "${GRF_SANITIZERS:-1}" != 0 ]; then
  # The in-process test executables (core, IDL, experiment runner, launcher); the multi-process
  # system tests run in the pass above.
  tests="tests/grf_unit_tests tests/idl/grf_idl_tests tests/experiments/grf_experiment_tests tests/launch/grf_launch_unit_tests"
  for san in address thread; do
    dir=$root/build-$san
    echo "== unit tests under GRF_SANITIZE=$san"
    BUILD_DIR=$dir BUILD_TYPE=RelWithDebInfo TARGETS="grf_unit_tests grf_idl_tests grf_experiment_tests grf_launch_unit_tests" \
      "$root/deploy/build.sh" -DGRF_SANITIZE=$san -DGRF_BUILD_BENCHMARKS=OFF
    for t in $tests; do
      (cd "$dir/$(dirname "$t")" && "./$(basename "$t")" --gtest_brief=1)
    done
  done
  echo "sanitizer passes: all test executables passed"
fi
