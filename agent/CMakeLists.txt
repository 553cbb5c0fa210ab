# grf-agent: one robot's GRF controller over DDS (grf_dds); the controller is the core's.
add_executable(grf-agent grf_agent_main.cpp agent_node.cpp)
target_link_libraries(grf-agent PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)
