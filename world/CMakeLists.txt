# The world's DDS-free core (roster, resend schedule, and the bridge's pose tracker and safety
# stops): unit-tested without DDS.
add_library(grf_world_core STATIC core/src/roster.cpp core/src/step_resends.cpp core/src/pose_tracker.cpp
                                  core/src/bridge_safety.cpp core/src/operator_control.cpp)
target_include_directories(grf_world_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_world_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags> spdlog::spdlog fmt::fmt)

# grf-world: the world of a distributed run over DDS (grf_dds), a shell around the core.
add_executable(grf-world grf_world_main.cpp world_node.cpp robot_link.cpp)
target_link_libraries(grf-world PRIVATE grf_world_core grf_dds grf_app grf_build_flags CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
