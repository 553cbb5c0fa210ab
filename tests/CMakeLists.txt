find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core: one file per concern, one executable.
file(GLOB GRF_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(grf_unit_tests ${GRF_UNIT_TESTS})
target_link_libraries(grf_unit_tests PRIVATE grf_core grf_build_flags GTest::gtest_main)
target_compile_definitions(grf_unit_tests PRIVATE
  GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(grf_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/idl/CMakeLists.txt)
  add_subdirectory(idl)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/system/CMakeLists.txt)
  add_subdirectory(system)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/CMakeLists.txt)
  add_subdirectory(experiments)
endif()
if(GRF_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
