#!/usr/bin/env bash
# Every test: install what is missing, build, check the style, run the whole suite with ctest; then the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer and under ThreadSanitizer; then the
# libFuzzer targets (fuzz/), built with clang, for a short run each and over their regression inputs.
# GRF_SANITIZERS=0 skips the sanitizer passes, GRF_FUZZ_TESTS=0 the fuzz tests (for a quick local run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/setup.sh" --tests
"$root/deploy/build.sh"
# Style: clang-format and clang-tidy (.clang-format, .clang-tidy) over every tracked C++ file; a
# new finding fails the run (deploy/check-style.sh lists it). About 5 minutes on 2 cores.
"$root/deploy/check-style.sh"
# The multi-process tests run real processes against deadlines on whatever machine this is; one
# that fails is run once more, alone, and reported as such. Unit tests are not retried.
# Left out unless asked for, to keep CI within its 30 minutes: the container tests (label
# containers: deploy/compose run as containers, image builds included; GRF_CONTAINER_TESTS=1) and
# the long runs (label long: 30 emulated e-pucks through the bridge, 2.5 minutes of real time;
# GRF_LONG_TESTS=1).
excluded=()
if [ "${GRF_CONTAINER_TESTS:-0}" = 1 ]; then
  echo "== container tests included (GRF_CONTAINER_TESTS=1; label containers)"
else
  excluded+=(containers)
  echo "== container tests skipped (label containers); run them with GRF_CONTAINER_TESTS=1 deploy/test.sh, or: cd build && ctest -L containers"
fi
if [ "${GRF_LONG_TESTS:-0}" = 1 ]; then
  echo "== long tests included (GRF_LONG_TESTS=1; label long)"
else
  excluded+=(long)
  echo "== long tests skipped (label long); run them with GRF_LONG_TESTS=1 deploy/test.sh, or: cd build && ctest -L long"
fi
ctest_select=()
if [ ${#excluded[@]} -gt 0 ]; then ctest_select=(-LE "^($(IFS='|'; echo "${excluded[*]}"))$"); fi
(
  cd "$root/build"
  if ! ctest --output-on-failure -j "$(nproc)" --timeout 600 "${ctest_select[@]}"; then
    failed=$(sed 's/^[0-9]*://' Testing/Temporary/LastTestsFailed.log | tr '\n' ' ')
    echo "== failed: $failed"
    for t in $failed; do
      case $t in
        system.* | launch.* | crossvendor.* | view.live_endpoints* | view.browser_live) ;;
        *) echo "== $t is not a multi-process test: not retried"; exit 1 ;;
      esac
    done
    echo "== running the failed multi-process tests once more, one at a time"
    ctest --output-on-failure --rerun-failed -j 1 --timeout 600
    echo "== FLAKY (failed, then passed alone): $failed"
  fi
)

if [ "${GRF_SANITIZERS:-1}" != 0 ]; then
  # The in-process test executables; the multi-process system tests run in the pass above.
  # AddressSanitizer + UndefinedBehaviorSanitizer: the core, the node cores, the experiment runner
  # and the launcher (not the IDL round trips: fastddsgen's code and Fast CDR, whose build under the
  # sanitizers cost CI minutes it does not have) and the view (its live state and HTTP server). ThreadSanitizer: those
  # whose code runs threads (the core's simulation and the application layer's signals in grf_unit_tests, the
  # experiment runner's jobs, the view's LiveView between the monitor and the HTTP threads); the node
  # cores, the IDL round trips and the launcher are single-threaded.
  for san in address thread; do
    if [ $san = address ]; then
      tests="tests/grf_unit_tests tests/grf_node_tests tests/experiments/grf_experiment_tests tests/launch/grf_launch_unit_tests tests/view/grf_view_tests"
    else
      tests="tests/grf_unit_tests tests/experiments/grf_experiment_tests tests/view/grf_view_tests"
    fi
    targets=$(for t in $tests; do basename "$t"; done | tr '\n' ' ')
    dir=$root/build-$san
    echo "== unit tests under GRF_SANITIZE=$san: $targets"
    # -O1 -g1 (line tables only), as the sanitizers' own documentation suggests: a cold ASan build
    # of these five executables took 8 min 42 s at RelWithDebInfo's -O2 -g and 5 min 28 s so, on 2 cores.
    BUILD_DIR=$dir BUILD_TYPE=RelWithDebInfo TARGETS="$targets" \
      "$root/deploy/build.sh" -DGRF_SANITIZE=$san -DGRF_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
    for t in $tests; do
      (cd "$dir/$(dirname "$t")" && "./$(basename "$t")" --gtest_brief=1)
    done
  done
  echo "sanitizer passes: all test executables passed"
fi

if [ "${GRF_FUZZ_TESTS:-1}" != 0 ]; then
  # The fuzz targets of the parsers (fuzz/README.md), in their own clang build: every library they
  # use compiled with libFuzzer's coverage and ASan + UBSan (GRF_FUZZ=ON), at -O1 -g1 with assertions on
  # (a cold build took 3 min 7 s so, 6 min 15 s at RelWithDebInfo's -O2 -g, on 2 cores). Label fuzz:
  # fuzz.<target>.short fuzzes each target 15 s from its committed corpus, fuzz.<target>.regressions
  # replays fuzz/regressions/<target>/ and the corpus.
  echo "== fuzz tests (GRF_FUZZ_TESTS=1; label fuzz in build-fuzz)"
  CC=clang CXX=clang++ BUILD_DIR=$root/build-fuzz BUILD_TYPE=RelWithDebInfo TARGETS=fuzz "$root/deploy/build.sh" \
    -DGRF_FUZZ=ON -DGRF_BUILD_TESTS=OFF -DGRF_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
  (cd "$root/build-fuzz" && ctest -L fuzz --output-on-failure -j "$(nproc)")
fi
