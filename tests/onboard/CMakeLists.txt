# Onboard agents (grf-agent --onboard) on emulated robots, with no world and no monitor: real
# grf-agent, grf-robot-emu and grf-twist-probe processes over UDP on loopback (onboard_test.py).
# Each test uses its own DDS domain (190-191), so they run in parallel with other tests.

# grf-twist-probe: prints every Twist sent to a scenario's robots as JSON lines.
add_executable(grf-twist-probe grf_twist_probe.cpp)
target_link_libraries(grf-twist-probe PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(drive IN ITEMS diff_drive holonomic)
  if(drive STREQUAL "diff_drive")
    set(domain 190)
  else()
    set(domain 191)
  endif()
  add_test(NAME onboard.${drive}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/onboard_test.py ${drive} --domain ${domain}
                   --bin-dir ${PROJECT_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(onboard.${drive} PROPERTIES LABELS "system;onboard" TIMEOUT 300
                       ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds")
endforeach()
