# grf-experiment: batches of in-process runs (the paper's protocol), resumable, aggregated.
add_library(grf_experiment STATIC runner/experiment.cpp runner/aggregate.cpp runner/statistics.cpp runner/shard.cpp
  runner/timing.cpp)
target_include_directories(grf_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/runner)
target_link_libraries(grf_experiment PUBLIC grf_core PRIVATE grf_build_flags yaml-cpp nlohmann_json::nlohmann_json)

add_executable(grf-experiment runner/grf_experiment_main.cpp)
target_link_libraries(grf-experiment PRIVATE grf_experiment grf_app grf_build_flags CLI11::CLI11)
