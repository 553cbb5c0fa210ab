# Cross-vendor tests: the ROS 2 robot interface against a second DDS implementation, Eclipse
# Cyclone DDS (shared/notes/cross-vendor.md). grf-cyclone-robots plays a swarm of holonomic robots
# as their hardware would, on Cyclone DDS, with C types that idlc generates at build time from
# the same idl/Ros2Types.idl that fastddsgen reads. Without Cyclone DDS (cyclonedds-dev,
# cyclonedds-tools) nothing here is built and the tests report themselves skipped.
#
# Domains 160-169 are this folder's (crossvendor.fastdds.* 160-163, crossvendor.bridge 165);
# the robots' namespaces carry the test's process id as well.

find_package(CycloneDDS CONFIG QUIET)
find_program(GRF_IDLC_EXECUTABLE idlc)

set(GRF_CROSSVENDOR_TESTS crossvendor.fastdds crossvendor.bridge)

if(NOT CycloneDDS_FOUND OR NOT GRF_IDLC_EXECUTABLE)
  set(reason "Cyclone DDS not found (CycloneDDS_DIR: ${CycloneDDS_DIR}, idlc: ${GRF_IDLC_EXECUTABLE}): install cyclonedds-dev and cyclonedds-tools (deploy/setup.sh)")
  message(STATUS "crossvendor: ${reason}; grf-cyclone-robots is not built and the crossvendor tests are skipped")
  foreach(name IN LISTS GRF_CROSSVENDOR_TESTS)
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIPPED: ${reason}'; exit 77")
    set_tests_properties(${name} PROPERTIES LABELS crossvendor SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

enable_language(C)

# idlc -l c: Ros2Types.c/.h with a <module>_<Type>_desc topic descriptor per type, type names
# "geometry_msgs::msg::dds_::Twist_" ... as fastddsgen writes them. -x final: what idlc 0.10
# assumes anyway, said explicitly (plain CDR, as Fast DDS 2.9 and ROS 2 write these types).
# -t: no type information in discovery, as with the Fast DDS side (generated without
# -typeobject) and a ROS 2 node: endpoints match by topic and type name.
set(GRF_CYCLONE_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GRF_ROS2_IDL ${PROJECT_SOURCE_DIR}/idl/Ros2Types.idl)
add_custom_command(
  OUTPUT ${GRF_CYCLONE_OUT}/Ros2Types.c ${GRF_CYCLONE_OUT}/Ros2Types.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GRF_CYCLONE_OUT}
  COMMAND ${GRF_IDLC_EXECUTABLE} -l c -x final -t -o ${GRF_CYCLONE_OUT} ${GRF_ROS2_IDL}
  DEPENDS ${GRF_ROS2_IDL}
  COMMENT "idlc -l c ${GRF_ROS2_IDL}"
  VERBATIM)

add_executable(grf-cyclone-robots cyclone_robots.c ${GRF_CYCLONE_OUT}/Ros2Types.c)
set_target_properties(grf-cyclone-robots PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(grf-cyclone-robots PRIVATE ${GRF_CYCLONE_OUT})
target_compile_options(grf-cyclone-robots PRIVATE -Wall -Wextra -Wpedantic)
# The generated source is idlc's, not ours: its warnings are not checked.
set_source_files_properties(${GRF_CYCLONE_OUT}/Ros2Types.c PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(grf-cyclone-robots PRIVATE CycloneDDS::ddsc m)

# Fast DDS (grf::dds, the ROS QoS profiles) against grf-cyclone-robots: Twist in, PoseStamped out.
# Both vendors over UDP on this host: the test uses the project's udp.xml profile and starts
# Cyclone on the loopback interface with multicast (unless CYCLONEDDS_URI says otherwise).
add_executable(grf_crossvendor_tests fastdds_cyclone_test.cpp)
target_link_libraries(grf_crossvendor_tests PRIVATE grf_dds grf_idl grf_core grf_build_flags GTest::gtest_main)
target_compile_definitions(grf_crossvendor_tests PRIVATE
  GRF_CYCLONE_ROBOTS="$<TARGET_FILE:grf-cyclone-robots>"
  GRF_FASTDDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/fastdds"
  GRF_CROSSVENDOR_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(grf_crossvendor_tests grf-cyclone-robots)
gtest_discover_tests(grf_crossvendor_tests TEST_PREFIX "crossvendor.fastdds." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS crossvendor TIMEOUT 180)

# The bridge end to end: grf-launch --mode bridge --robots external with grf-cyclone-robots as the
# robots (bridge_test.sh): they move, and the swarm segregates.
add_test(NAME crossvendor.bridge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_test.sh)
set_tests_properties(crossvendor.bridge PROPERTIES
  ENVIRONMENT "GRF_BUILD_DIR=${PROJECT_BINARY_DIR};GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work;GRF_TEST_DOMAIN=165"
  LABELS crossvendor TIMEOUT 420 SKIP_RETURN_CODE 77)
