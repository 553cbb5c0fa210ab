# grf-robot-emu: emulated robots on the ROS 2 wire. Its DDS-free core (the base's kinematics,
# the motion-capture model) is unit-tested without DDS.
add_library(grf_emulator_core STATIC core/src/robot_body.cpp core/src/mocap.cpp)
target_include_directories(grf_emulator_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_emulator_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags>)

add_executable(grf-robot-emu grf_robot_emu_main.cpp emulator_node.cpp)
target_link_libraries(grf-robot-emu PRIVATE grf_emulator_core grf_dds grf_app grf_build_flags CLI11::CLI11)
