# The world's DDS-free core (roster, resend schedule): unit-tested without DDS, and the base
# of the hardware bridge to come.
add_library(grf_world_core STATIC core/src/roster.cpp core/src/step_resends.cpp)
target_include_directories(grf_world_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_world_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags> spdlog::spdlog)

# grf-world: the world of a distributed run over DDS (grf_dds), a shell around the core.
add_executable(grf-world grf_world_main.cpp world_node.cpp)
target_link_libraries(grf-world PRIVATE grf_world_core grf_dds grf_app grf_build_flags CLI11::CLI11)
