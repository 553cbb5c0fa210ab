# grf-monitor: swarm metrics of a distributed run over DDS, written with the core's writers.
add_executable(grf-monitor grf_monitor_main.cpp monitor_node.cpp)
target_link_libraries(grf-monitor PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)
