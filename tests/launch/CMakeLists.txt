# grf-launch: its pieces (unit tests, no DDS) and whole runs of the real processes (system tests).
add_executable(grf_launch_unit_tests launch_unit_test.cpp)
target_link_libraries(grf_launch_unit_tests PRIVATE grf_launch grf_build_flags GTest::gtest_main)
target_compile_definitions(grf_launch_unit_tests PRIVATE GRF_FASTDDS_PROFILES_DIR="${PROJECT_SOURCE_DIR}/deploy/fastdds")
# gtest_add_tests (sources scanned at configure time), not gtest_discover_tests: CMake 3.25's
# gtest_discover_tests splits a list given in PROPERTIES (LABELS "a;b" becomes LABELS a plus a
# property named b), so ctest -L sanitize would not select these.
gtest_add_tests(TARGET grf_launch_unit_tests SOURCES launch_unit_test.cpp TEST_LIST grf_launch_unit_test_names)
set_tests_properties(${grf_launch_unit_test_names} PROPERTIES LABELS "unit;launch;sanitize" TIMEOUT 60)

# The system tests run the real grf-launch, grf-world, grf-agent, grf-monitor and grf-sim. Each
# runs on its own DDS domain, so they can run in parallel with each other and with other tests.
set(GRF_LAUNCH_TEST ${CMAKE_CURRENT_SOURCE_DIR}/launch_system_test.sh)
set(GRF_LAUNCH_TEST_ENV
  GRF_BUILD_DIR=${PROJECT_BINARY_DIR}
  GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(t IN ITEMS parity parity-adaptive parity-minimal parity-minimal-70 parity-pso sigint kill-agent kill-launcher discovery source-peer source-mismatch)
  add_test(NAME launch.${t} COMMAND bash ${GRF_LAUNCH_TEST} ${t})
endforeach()
set_tests_properties(launch.parity PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=171")
set_tests_properties(launch.parity-adaptive PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=191")
set_tests_properties(launch.parity-minimal PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=187")
set_tests_properties(launch.parity-pso PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=188")
set_tests_properties(launch.parity-minimal-70 PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=189")
set_tests_properties(launch.sigint PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=172")
set_tests_properties(launch.kill-agent PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=173")
set_tests_properties(launch.kill-launcher PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=174")
set_tests_properties(launch.discovery PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=176")
set_tests_properties(launch.source-peer PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=185")
set_tests_properties(launch.source-mismatch PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=186")
set_tests_properties(launch.parity launch.parity-adaptive launch.parity-minimal launch.parity-minimal-70 launch.parity-pso launch.sigint launch.kill-agent launch.kill-launcher
  launch.discovery launch.source-peer launch.source-mismatch PROPERTIES
  LABELS "system;launch" TIMEOUT 180 SKIP_RETURN_CODE 77)

# Two network namespaces joined by a veth pair: world and monitor in one, the agents in the other,
# over UDP. Needs root and `ip netns`; skipped (77) otherwise.
add_test(NAME launch.lan-netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lan_netns_test.sh)
set_tests_properties(launch.lan-netns PROPERTIES
  ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=175"
  LABELS "system;netns;launch" TIMEOUT 180 SKIP_RETURN_CODE 77)

# The paper's swarm sizes and lossy links (scale_test.sh): 150 agents on this host; the default
# scenario at 5 % and 30 % UDP loss in a network namespace; 150 agents on four namespaces with
# 10 % loss on one. Every run byte-identical to grf-sim. A swarm of more than 114 robots uses the
# ports of the next domain too (participant.hpp): 100-101 and 106-107 are theirs.
set(GRF_SCALE_TEST ${CMAKE_CURRENT_SOURCE_DIR}/scale_test.sh)
add_test(NAME launch.swarm150 COMMAND bash ${GRF_SCALE_TEST} swarm)
set_tests_properties(launch.swarm150 PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=100"
  LABELS "system;launch" TIMEOUT 500 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME launch.loss-netns COMMAND bash ${GRF_SCALE_TEST} loss)
set_tests_properties(launch.loss-netns PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=104"
  LABELS "system;netns;launch" TIMEOUT 500 SKIP_RETURN_CODE 77)
add_test(NAME launch.hosts-netns COMMAND bash ${GRF_SCALE_TEST} hosts)
set_tests_properties(launch.hosts-netns PROPERTIES ENVIRONMENT "${GRF_LAUNCH_TEST_ENV};GRF_TEST_DOMAIN=106"
  LABELS "system;netns;launch" TIMEOUT 700 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The compose file's structure (no container engine is needed).
add_test(NAME deploy.compose-check COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/compose/check.sh)
set_tests_properties(deploy.compose-check PROPERTIES LABELS "deploy")
add_test(NAME deploy.systemd-check COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/systemd/check.sh)
set_tests_properties(deploy.systemd-check PROPERTIES LABELS "deploy")
