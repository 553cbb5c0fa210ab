cmake_minimum_required(VERSION 3.25)
project(grf_swarm VERSION 0.1.0 LANGUAGES CXX)

# The project's own code is C++20; the fastddsgen output is built as C++17 (see idl/).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRF_BUILD_TESTS "Build the tests" ON)
option(GRF_BUILD_BENCHMARKS "Build the benchmarks" ON)
set(GRF_SANITIZE "" CACHE STRING "Sanitizers: empty, address (ASan+UBSan) or thread (TSan)")
option(GRF_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

# Warnings and floating-point rules for the project's own targets.
# -ffp-contract=off: no fused multiply-add contraction, so vectorised and scalar
# code paths (and builds for other CPUs) round identically: runs stay bit-exact.
# -fno-trapping-math lets comparisons become vector selects; it changes no value.
add_library(grf_build_flags INTERFACE)
target_compile_options(grf_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -fno-trapping-math
  $<$<CONFIG:Release>:-O3>)

if(GRF_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(GRF_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT GRF_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GRF_SANITIZE must be empty, 'address' or 'thread', not '${GRF_SANITIZE}'")
endif()
# GRF_FUZZ: every target compiled with libFuzzer's coverage and ASan + UBSan (fuzz/instrument.cmake).
if(GRF_FUZZ)
  include(fuzz/instrument.cmake)
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(agent)
add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(view)
add_subdirectory(monitor)
add_subdirectory(emulator)
add_subdirectory(launcher)
add_subdirectory(security)
add_subdirectory(experiments)

include(deploy/install.cmake)

if(GRF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The fuzz targets and their ctest runs (label fuzz), also with GRF_BUILD_TESTS=OFF.
if(GRF_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
