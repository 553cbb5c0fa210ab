# Onboard agents (grf-agent --onboard) on emulated robots, with no world and no monitor: real
# grf-agent, grf-robot-emu and grf-twist-probe processes over UDP on loopback (onboard_test.py).
# Each test uses its own DDS domain (190-192), so they run in parallel with other tests.

# grf-twist-probe: prints every Twist sent to a scenario's robots as JSON lines.
add_executable(grf-twist-probe grf_twist_probe.cpp)
target_link_libraries(grf-twist-probe PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# diff_drive, holonomic: the agents and the robots only; monitor: grf-monitor --onboard watching them.
set(domain 190)
foreach(test IN ITEMS diff_drive holonomic monitor)
  add_test(NAME onboard.${test}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/onboard_test.py ${test} --domain ${domain}
                   --bin-dir ${PROJECT_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(onboard.${test} PROPERTIES LABELS "system;onboard" TIMEOUT 300
                       ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds")
  math(EXPR domain "${domain} + 1")
endforeach()
