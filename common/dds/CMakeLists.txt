# grf_dds: the DDS layer (participants from the XML profiles of deploy/fastdds/, topic QoS,
# typed publish/subscribe helpers, IDL <-> core conversions, validation of received samples).
# The core (grf_core) has no DDS in it; this library is what the processes add on top.
add_library(grf_dds STATIC
  src/content_filter.cpp
  src/convert.cpp
  src/hubs.cpp
  src/participant.cpp
  src/pubsub.cpp
  src/qos.cpp
  src/ros2.cpp
  src/validate.cpp
  src/world_follower.cpp)
target_include_directories(grf_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(grf_dds
  PUBLIC grf_core grf_idl spdlog::spdlog fmt::fmt
  PRIVATE $<BUILD_INTERFACE:grf_build_flags>)
