#!/usr/bin/env bash
# Configures and builds grf-swarm into BUILD_DIR (default: build), type BUILD_TYPE (default
# Release). Extra arguments go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} "$@" >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log"; exit 1; }
# TARGETS (space separated) limits what is built, e.g. TARGETS="grf_unit_tests".
cmake --build "$build_dir" -j "$jobs" ${TARGETS:+--target $TARGETS}
