# grf-sim: the world core and the agent core in one process, no DDS (experiments, parity checks).
add_executable(grf-sim grf_sim_main.cpp)
target_link_libraries(grf-sim PRIVATE grf_core grf_app grf_build_flags CLI11::CLI11)
