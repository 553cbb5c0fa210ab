# The agent's DDS-free core (which input to answer, its lifecycle, peer mode's neighbourhood, the
# onboard agent's steps, own pose and safety stops):
# unit-tested without DDS; the controller itself is the common core's (makeController).
add_library(grf_agent_core STATIC core/src/step_inputs.cpp core/src/lifecycle.cpp core/src/peer_neighbourhood.cpp
  core/src/onboard.cpp)
target_include_directories(grf_agent_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_agent_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags> spdlog::spdlog)

# grf-agent: one robot's GRF controller over DDS (grf_dds), a shell around the core.
add_executable(grf-agent grf_agent_main.cpp agent_node.cpp onboard_node.cpp)
target_link_libraries(grf-agent PRIVATE grf_agent_core grf_dds grf_app grf_build_flags CLI11::CLI11)
