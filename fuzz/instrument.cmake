# Included by the top-level CMakeLists.txt when GRF_FUZZ is ON, before any target is defined:
# every target of the tree (the project's libraries the fuzz targets link, and the generated IDL
# code) is compiled with libFuzzer's coverage instrumentation and AddressSanitizer +
# UndefinedBehaviorSanitizer, so the fuzzers see into the parsers and any memory error or UB in
# them aborts the run. The fuzz executables themselves link with -fsanitize=fuzzer (fuzz/).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "GRF_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a "
    "fresh build directory with CC=clang CXX=clang++ (Debian: apt-get install clang libclang-rt-14-dev)")
endif()
if(NOT GRF_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GRF_FUZZ=ON brings its own sanitizers (ASan + UBSan): leave GRF_SANITIZE empty")
endif()
# -fno-sanitize-recover: any UB report is a finding (the fuzzer stops on it, with the input).
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
