# Unit tests of the DDS layer (common/dds): conversions, validation, content filter, QoS,
# profiles. Added from tests/system/CMakeLists.txt.
add_executable(grf_dds_tests ${CMAKE_CURRENT_LIST_DIR}/dds_unit_test.cpp)
target_link_libraries(grf_dds_tests PRIVATE grf_dds grf_build_flags GTest::gtest_main)
gtest_discover_tests(grf_dds_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;dds")

# The robot partitions of the per-robot topics (topics.hpp, robot_writer.hpp).
add_executable(grf_robot_partition_tests ${CMAKE_CURRENT_LIST_DIR}/robot_partition_test.cpp)
target_link_libraries(grf_robot_partition_tests PRIVATE grf_dds grf_build_flags GTest::gtest_main)
gtest_discover_tests(grf_robot_partition_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;dds")

# Participant ids and the star transport's hub participants (participant.hpp, hubs.hpp).
add_executable(grf_star_hubs_tests ${CMAKE_CURRENT_LIST_DIR}/star_hubs_test.cpp)
target_link_libraries(grf_star_hubs_tests PRIVATE grf_dds grf_build_flags GTest::gtest_main)
gtest_discover_tests(grf_star_hubs_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;dds")
