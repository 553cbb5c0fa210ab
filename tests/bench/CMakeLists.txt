find_package(benchmark REQUIRED)
# Speed is measured here, never asserted in tests.
add_executable(grf_bench sampler_bench.cpp)
target_link_libraries(grf_bench PRIVATE grf_core grf_build_flags benchmark::benchmark)
# The lock-step pattern over raw UDP loopback: the machine's ceiling for grf-launch (scale_bench.sh).
add_executable(grf_lockstep_floor_bench lockstep_floor_bench.cpp)
target_link_libraries(grf_lockstep_floor_bench PRIVATE grf_build_flags)
# The published GRF code's seed gap between its two clock reads (published_draws.hpp).
add_executable(grf_published_seed_gap published_seed_gap.cpp)
target_link_libraries(grf_published_seed_gap PRIVATE grf_build_flags)
