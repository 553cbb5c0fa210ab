# Round-trip tests of the generated DDS types (idl/). Built as C++17 like the generated code:
# comparing the generated types (fastrtps fixed_string members) is ambiguous under C++20.
add_executable(grf_idl_tests idl_roundtrip_test.cpp)
set_target_properties(grf_idl_tests PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
target_link_libraries(grf_idl_tests PRIVATE grf_idl grf_build_flags GTest::gtest_main)
gtest_discover_tests(grf_idl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS idl)

# The ROS 2 messages (idl/Ros2Types.idl) byte for byte against hand-written arrays, and the type
# names, topic names and QoS a ROS 2 node would use. C++20 like the project's code: it compares
# fields, never whole generated types.
add_executable(grf_ros2_wire_tests ros2_wire_test.cpp)
target_link_libraries(grf_ros2_wire_tests PRIVATE grf_dds grf_idl grf_core grf_build_flags GTest::gtest_main)
gtest_discover_tests(grf_ros2_wire_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS idl)
