# libFuzzer targets of the project's parsers (fuzz/README.md). Added by the top-level
# CMakeLists.txt when GRF_FUZZ is ON, after fuzz/instrument.cmake compiled every target with
# -fsanitize=fuzzer-no-link,address,undefined; the fuzz executables link with -fsanitize=fuzzer
# (libFuzzer's main). Build them with `ninja fuzz`; their ctest runs carry the label fuzz.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: GRF_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure a fresh build directory with CC=clang CXX=clang++")
endif()

add_custom_target(fuzz)

set(GRF_FUZZ_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_test.sh)
# Seconds of each fuzz.<target>.short test (fuzz/run_test.sh).
set(GRF_FUZZ_SHORT_SECONDS 15 CACHE STRING "Seconds each fuzz.<target>.short ctest test fuzzes")

# grf_fuzz_target(NAME LIBS...): NAME.cpp linked with LIBS, with its tests:
#   fuzz.NAME.short        fuzzes for GRF_FUZZ_SHORT_SECONDS from a copy of corpus/NAME
#   fuzz.NAME.regressions  runs every file of regressions/NAME and corpus/NAME once
#   fuzz.NAME.known        only while regressions/NAME/known-* exist (see below)
function(grf_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} grf_build_flags)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz ${name})
  add_test(NAME fuzz.${name}.short
           COMMAND bash ${GRF_FUZZ_RUN} short $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR} ${GRF_FUZZ_SHORT_SECONDS})
  add_test(NAME fuzz.${name}.regressions
           COMMAND bash ${GRF_FUZZ_RUN} regressions $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR})
  math(EXPR short_timeout "${GRF_FUZZ_SHORT_SECONDS} + 120")
  set_tests_properties(fuzz.${name}.short PROPERTIES LABELS fuzz TIMEOUT ${short_timeout})
  set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz TIMEOUT 300)
  # Open findings its target tolerates until fixed (regressions/<target>/known-*, fuzz/README.md):
  # the test fails once one no longer reproduces with GRF_FUZZ_STRICT=1 (the fix has landed).
  file(GLOB known CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/known-*)
  if(known)
    add_test(NAME fuzz.${name}.known
             COMMAND bash ${GRF_FUZZ_RUN} known $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz.${name}.known PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

# The scenario parser with --set overrides (common/core).
grf_fuzz_target(fuzz_scenario grf_core)
# The experiment file parser (experiments/runner), with the scenarios it names.
grf_fuzz_target(fuzz_experiment grf_experiment grf_core yaml-cpp)
# CDR samples of every topic type through deserialize, the validators and the converters. The
# three grf_dds sources it needs are compiled in, not the library: clang 14 does not compile
# common/dds/src/participant.cpp as C++20 (an operator== template of Fast DDS 2.9's
# fastrtps/types/TypesBase.h makes a comparison in fmt's core.h ambiguous; gcc accepts it).
grf_fuzz_target(fuzz_cdr grf_idl grf_core spdlog::spdlog fmt::fmt)
target_sources(fuzz_cdr PRIVATE ${PROJECT_SOURCE_DIR}/common/dds/src/validate.cpp
                                ${PROJECT_SOURCE_DIR}/common/dds/src/convert.cpp
                                ${PROJECT_SOURCE_DIR}/common/dds/src/ros2.cpp)
target_include_directories(fuzz_cdr PRIVATE ${PROJECT_SOURCE_DIR}/common/dds/include)
# grf-launch's options, count and range parsing, --http endpoints, the run's plan.
grf_fuzz_target(fuzz_launch_args grf_launch grf_view_core grf_core CLI11::CLI11)
