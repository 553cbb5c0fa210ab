# The experiment runner: statistics, resuming, aggregation, and the report generator.
add_executable(grf_experiment_tests experiment_test.cpp statistics_test.cpp)
target_link_libraries(grf_experiment_tests PRIVATE grf_experiment grf_build_flags nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(grf_experiment_tests PRIVATE GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(grf_experiment_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_test(NAME report.tiny_experiment
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:grf-experiment> ${PROJECT_SOURCE_DIR})
set_tests_properties(report.tiny_experiment PROPERTIES LABELS report TIMEOUT 300)

add_test(NAME experiments.shards
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_test.sh $<TARGET_FILE:grf-experiment> ${PROJECT_SOURCE_DIR})
set_tests_properties(experiments.shards PROPERTIES LABELS experiments TIMEOUT 300)
