#!/usr/bin/env bash
# The CMake package (deploy/install.cmake, deploy/grf-swarmConfig.cmake.in): cmake --install puts
# this build tree into an empty prefix; a small downstream project, written here, finds it with
# find_package(grf-swarm CONFIG REQUIRED) and nothing else pointing at this tree, builds one
# program against grf::core (loads a scenario, prints its robot count and grf::version()) and one
# against grf::dds (a core <-> IDL conversion and a QoS from the DDS layer), and runs them.
# Removes everything it made.
# Environment (set by ctest): GRF_BUILD_DIR, GRF_SOURCE_DIR, GRF_TEST_WORK.
set -euo pipefail
build=${GRF_BUILD_DIR:?}
source_dir=${GRF_SOURCE_DIR:?}
work=${GRF_TEST_WORK:?}/find-package
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/src"
trap '[ $? -eq 0 ] && rm -rf "$work"' EXIT

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.out" 2>&1 || { tail -20 "$work/install.out"; fail "cmake --install failed"; }
config=$(find "$prefix" -name grf-swarmConfig.cmake)
[ -n "$config" ] || fail "no grf-swarmConfig.cmake under $prefix"
echo "-- installed: ${config#"$prefix"/}, $(find "$prefix/include" -name '*.h*' | wc -l) headers," \
  "$(find "$prefix" -name 'libgrf_*.a' -printf '%f ')"
# The installed package must not point back at the build machine's trees.
if grep -rlF -e "$source_dir" -e "$build" "$(dirname "$config")"; then
  fail "the installed CMake files name the source or build tree"
fi

cat >"$work/src/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.25)
project(grf_downstream LANGUAGES CXX)
find_package(grf-swarm 0.1 CONFIG REQUIRED)
add_executable(core_probe core_probe.cpp)
target_link_libraries(core_probe PRIVATE grf::core)
target_compile_definitions(core_probe PRIVATE PACKAGE_VERSION="${grf-swarm_VERSION}")
add_executable(dds_probe dds_probe.cpp)
target_link_libraries(dds_probe PRIVATE grf::dds)
add_executable(node_probe node_probe.cpp)
target_link_libraries(node_probe PRIVATE grf::world_core grf::agent_core grf::monitor_core)
EOF
cat >"$work/src/node_probe.cpp" <<'EOF'
// The process cores from outside the project: a roster, an agent's input rules, a frame assembler.
#include <chrono>
#include <cstdio>
#include "grf/agent/step_inputs.hpp"
#include "grf/monitor/frame_assembler.hpp"
#include "grf/world/roster.hpp"
int main() {
  grf::world::Roster roster(grf::world::RosterSettings{2, true, 1.0, 0.5});
  const auto now = std::chrono::steady_clock::now();
  roster.onStatus(0, grf::AgentState::Running, now);
  grf::agent::StepInputs inputs;
  inputs.onSensing(4, 0);
  grf::monitor::FrameAssembler frames;
  frames.onSwarm(0, 0);
  const auto d = frames.onSwarm(3, 0);
  std::printf("present=%s robot1=%s repeat=%s given_up=%llu\n", roster.allActive() ? "all" : "some",
              grf::world::presenceName(roster.presence(1)), grf::agent::inputActionName(inputs.onSensing(4, 1)),
              static_cast<unsigned long long>(d.givenUp()));
  return 0;
}
EOF
cat >"$work/src/core_probe.cpp" <<'EOF'
#include <cstdio>
#include <cstring>
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const grf::Scenario s = grf::loadScenario(argv[1], {"groups.size=7"});
  std::printf("%s robots=%u groups=%u version=%s package=%s\n", s.name.c_str(), s.robotCount(), s.groupCount(),
              grf::version(), std::strcmp(grf::version(), PACKAGE_VERSION) == 0 ? "same" : PACKAGE_VERSION);
  return 0;
}
EOF
cat >"$work/src/dds_probe.cpp" <<'EOF'
#include <cstdio>
#include "GrfTypes.h"
#include "grf/dds/convert.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"
int main() {
  grf::Circle c;
  c.centre = {0.25, -1.5};
  c.radius = 0.125;
  grf_msgs::Circle m;
  grf::dds::toMsg(c, m);
  const grf::Circle back = grf::dds::fromMsg(m);
  const auto qos = grf::dds::writerQos(grf::dds::TopicKind::Sensing, grf::dds::QosSettings{});
  std::printf("%s circle=%g,%g,%g keyed=%d history=%d\n", grf::dds::topics::kSensing, back.centre.x, back.centre.y,
              back.radius, grf::dds::isKeyed(grf::dds::TopicKind::Sensing) ? 1 : 0, static_cast<int>(qos.history().kind));
  return 0;
}
EOF
cat >"$work/two-groups.yaml" <<'EOF'
name: downstream
groups:
  count: 2
  size: 3
EOF

# Only the prefix: no GRF_* variables, no path into this tree.
(cd "$work" && env -u GRF_FASTDDS_PROFILES cmake -S src -B bld -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >configure.out 2>&1) || { tail -30 "$work/configure.out"; fail "the downstream project did not configure"; }
grep -q "grf-swarm" "$work/bld/CMakeCache.txt" || fail "no grf-swarm in the downstream cache"
(cd "$work" && cmake --build bld -j "${JOBS:-2}" >build.out 2>&1) || { tail -30 "$work/build.out"; fail "the downstream project did not build"; }

out=$("$work/bld/core_probe" "$work/two-groups.yaml")
echo "-- core_probe: $out"
version=$(sed -n 's/^project(grf_swarm VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")
[ "$out" = "downstream robots=14 groups=2 version=$version package=same" ] || fail "core_probe printed '$out'"
out=$("$work/bld/core_probe" "$prefix/share/grf-swarm/scenarios/default.yaml")
[[ $out == "default robots="*" version=$version package=same" ]] || fail "core_probe on the installed default.yaml printed '$out'"

out=$("$work/bld/dds_probe")
echo "-- dds_probe: $out"
[[ $out == "grf/sensing circle=0.25,-1.5,0.125 keyed=1 history="* ]] || fail "dds_probe printed '$out'"

out=$("$work/bld/node_probe")
echo "-- node_probe: $out"
[ "$out" = "present=some robot1=absent repeat=repeat given_up=2" ] || fail "node_probe printed '$out'"
echo "-- ok"
