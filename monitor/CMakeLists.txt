# The monitor's DDS-free core (which frames to record, from grf/swarm or from onboard agents' grf/state): unit-tested without DDS, and the base
# of the live view to come. The outputs are the common core's RunRecorder, as in grf-sim.
add_library(grf_monitor_core STATIC core/src/frame_assembler.cpp core/src/state_frames.cpp)
target_include_directories(grf_monitor_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_monitor_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags>)

# grf-monitor: swarm metrics of a distributed run over DDS (grf_dds), a shell around the core.
add_executable(grf-monitor grf_monitor_main.cpp monitor_node.cpp)
target_link_libraries(grf-monitor PRIVATE grf_monitor_core grf_view_http grf_dds grf_app grf_build_flags CLI11::CLI11)
