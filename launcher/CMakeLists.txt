# grf-launch: starts a whole distributed run on one host (monitor, world, one agent per robot),
# supervises it and stops it cleanly. No DDS in it: it only runs the other processes.
add_library(grf_launch STATIC child_process.cpp shm_cleanup.cpp launcher.cpp)
target_include_directories(grf_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grf_launch
  PUBLIC grf_core
  PRIVATE grf_view_core grf_app grf_build_flags nlohmann_json::nlohmann_json)

add_executable(grf-launch grf_launch_main.cpp)
target_link_libraries(grf-launch PRIVATE grf_launch grf_view_core grf_app grf_build_flags CLI11::CLI11)
