# grf-world: the world of a distributed run over DDS (grf_dds).
add_executable(grf-world grf_world_main.cpp world_node.cpp)
target_link_libraries(grf-world PRIVATE grf_dds grf_app grf_build_flags CLI11::CLI11)
