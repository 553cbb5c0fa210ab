# grf_app: what every program of grf-swarm shares and DDS has nothing to do with: the stop
# signals, the spdlog set-up (--log-level, $GRF_LOG_LEVEL) and the terminal status line. The
# core stays free of it (no spdlog on a robot's controller path); grf-sim links it, not grf_dds.
add_library(grf_app STATIC src/app.cpp src/logging.cpp src/signals.cpp src/status_line.cpp)
target_include_directories(grf_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grf_app
  PUBLIC spdlog::spdlog fmt::fmt CLI11::CLI11
  PRIVATE grf_build_flags)
