# System tests of the distributed runtime: real grf-world, grf-monitor and grf-agent processes
# over shared memory, started by tests/system/run_system_test.py (not by grf-launch).
# Every test uses its own DDS domain (run.domain via --set) so ctest -j2 runs them side by side.

# The unit tests of the DDS layer live in tests/dds/.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../dds ${CMAKE_CURRENT_BINARY_DIR}/dds)

# grf-probe: publishes malformed samples and reports AgentStatus, for the fault tests.
add_executable(grf-probe grf_probe.cpp)
target_link_libraries(grf-probe PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(GRF_SYSTEM_DRIVER ${CMAKE_CURRENT_SOURCE_DIR}/run_system_test.py)
set(GRF_SYSTEM_ARGS --bin-dir ${PROJECT_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
                    --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)

function(grf_system_test name domain timeout)
  add_test(NAME system.${name}
           COMMAND ${Python3_EXECUTABLE} ${GRF_SYSTEM_DRIVER} ${name} --domain ${domain} ${GRF_SYSTEM_ARGS} ${ARGN})
  set_tests_properties(system.${name} PROPERTIES LABELS "system" TIMEOUT ${timeout}
                       ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds")
endfunction()

# Domains 200-229 are this folder's (tests/launch uses others).
grf_system_test(parity_noise0 200 240)
grf_system_test(parity_noise6 201 240)
grf_system_test(realtime 202 180)
grf_system_test(peer 203 240)
grf_system_test(fault_kill 204 240)
grf_system_test(fault_kill_lockstep 205 240)
grf_system_test(fault_inject 206 240)
grf_system_test(duplicate_agent 207 240)
grf_system_test(world_killed 208 240)
grf_system_test(monitor_restart 209 240)
grf_system_test(world_restart 210 300)
grf_system_test(world_restart_pso 216 300)
grf_system_test(world_killed_realtime 211 240)
# Bridge mode: grf-world --mode bridge with grf-robot-emu over UDP (the ROS 2 topics).
grf_system_test(bridge 212 240)
grf_system_test(bridge_safety 213 240)
grf_system_test(bridge_peer 215 240)
# The acceptance run (2.5 minutes of real time): label long, left out of deploy/test.sh unless
# GRF_LONG_TESTS=1.
grf_system_test(bridge_epuck_5x6 214 600)
set_tests_properties(system.bridge_epuck_5x6 PROPERTIES LABELS "system;long")
