find_package(GTest REQUIRED)
include(GoogleTest)

# DDS domains: every multi-process test and benchmark has its own, so that ctest -j runs them
# side by side and an ad hoc run never talks to a test (one that shares a domain and topic names
# with another run receives its samples). Ranges: 100-107 tests/launch scale; 120-139
# tests/bench/scale_bench.sh; 140-149 ad hoc runs by hand; 150-159 tests/bench/bridge_bench.sh;
# 160-169 tests/crossvendor; 171-181 tests/launch, tests/install and tests/containers; 185-186
# tests/launch (--source); 190-192 tests/onboard; 200-229 tests/system; 225-231 tests/dds; 108-111
# tests/view and tests/bench/view_bench.sh; 112-113 tests/security; 187-189 tests/launch (parity-minimal, parity-pso, parity-minimal-70). HTTP ports (tests/view, view_bench): 18100-18139.

# Unit tests of the core: one file per concern, one executable.
file(GLOB GRF_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(grf_unit_tests ${GRF_UNIT_TESTS})
target_link_libraries(grf_unit_tests PRIVATE grf_core grf_app grf_build_flags yaml-cpp GTest::gtest_main)
target_include_directories(grf_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
target_compile_definitions(grf_unit_tests PRIVATE
  GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(grf_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Unit tests of the processes' DDS-free cores (world roster and bridge, agent inputs, monitor frames,
# the robot emulator).
file(GLOB GRF_NODE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*_test.cpp)
add_executable(grf_node_tests ${GRF_NODE_TESTS})
target_link_libraries(grf_node_tests PRIVATE grf_world_core grf_agent_core grf_monitor_core grf_emulator_core grf_build_flags
                                             GTest::gtest_main)
target_include_directories(grf_node_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
gtest_discover_tests(grf_node_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The real programs with negative, fractional and too large counts (--steps -5 ...) and unknown
# log levels: exit code 2 and a message naming the option and the value (grf/cli_counts.hpp,
# grf/app/logging.hpp).
add_test(NAME unit.negative_counts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit/negative_counts_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(unit.negative_counts PROPERTIES LABELS unit TIMEOUT 300)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/idl/CMakeLists.txt)
  add_subdirectory(idl)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/system/CMakeLists.txt)
  add_subdirectory(system)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/launch/CMakeLists.txt)
  add_subdirectory(launch)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/onboard/CMakeLists.txt)
  add_subdirectory(onboard)
endif()
if(GRF_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crossvendor/CMakeLists.txt)
  add_subdirectory(crossvendor)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/CMakeLists.txt)
  add_subdirectory(experiments)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/security/CMakeLists.txt)
  add_subdirectory(security)
endif()
add_subdirectory(view)

# The Debian package: cpack builds it, its programs run from an unpacked tree (install/).
add_test(NAME install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh)
set_tests_properties(install.deb PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work;GRF_TEST_DOMAIN=178"
  LABELS "system;install" TIMEOUT 300)
add_test(NAME install.fresh-root COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/fresh_root_test.sh)
set_tests_properties(install.fresh-root PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work;GRF_TEST_DOMAIN=179"
  LABELS "system;install" TIMEOUT 900 SKIP_RETURN_CODE 77)
# The CMake package: cmake --install into a temporary prefix, then a downstream project built with
# find_package(grf-swarm CONFIG) against grf::core and grf::dds (install/find_package_test.sh).
add_test(NAME install.find-package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/find_package_test.sh)
set_tests_properties(install.find-package PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work"
  LABELS "install" TIMEOUT 600)

# deploy/compose really run (tests/containers/compose_test.sh): the default scenario as 20 containers
# over UDP, byte-identical to grf-sim. Needs a docker engine (or root to start one) and docker-compose;
# builds the images when missing or stale (cold: about 10 minutes), so deploy/test.sh runs it only
# with GRF_CONTAINER_TESTS=1 (label containers). Skipped (77) where it cannot run.
add_test(NAME containers.compose COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/containers/compose_test.sh)
set_tests_properties(containers.compose PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work;GRF_TEST_DOMAIN=180"
  LABELS "containers" TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# The compose variant with emulated robots (deploy/compose/docker-compose.bridge.yml): the world as
# the bridge to grf-robot-emu's e-pucks in containers, in real time; the swarm must segregate.
add_test(NAME containers.compose_bridge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/containers/compose_test.sh)
set_tests_properties(containers.compose_bridge PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work;GRF_TEST_DOMAIN=181;GRF_COMPOSE_VARIANT=bridge"
  LABELS "containers" TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
