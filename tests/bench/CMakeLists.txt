find_package(benchmark REQUIRED)
# Speed is measured here, never asserted in tests.
add_executable(grf_bench sampler_bench.cpp)
target_link_libraries(grf_bench PRIVATE grf_core grf_build_flags benchmark::benchmark)
