# The view of a swarm (issue 11, view/PROTOCOL.md): one page, served live by grf-monitor --http
# and for finished runs by grf-view.
#   grf_view_core  DDS-free: what a live view holds (LiveView), the protocol's JSON, runs read back
#   grf_view_http  the HTTP server on cpp-httplib, with the page compiled in
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

add_library(grf_view_core STATIC core/src/http_endpoint.cpp core/src/view_json.cpp core/src/live_view.cpp
                                 core/src/recorded_run.cpp)
target_include_directories(grf_view_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(grf_view_core PUBLIC grf_core PRIVATE $<BUILD_INTERFACE:grf_build_flags> fmt::fmt)

set(GRF_VIEW_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/web/view.html)
set(GRF_VIEW_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp)
add_custom_command(OUTPUT ${GRF_VIEW_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${GRF_VIEW_PAGE} -DOUTPUT=${GRF_VIEW_PAGE_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${GRF_VIEW_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Compiling in the view page")
add_library(grf_view_http STATIC http/view_server.cpp ${GRF_VIEW_PAGE_CPP})
target_include_directories(grf_view_http PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/http>)
target_link_libraries(grf_view_http PUBLIC grf_view_core PRIVATE $<BUILD_INTERFACE:grf_build_flags>
                                                                 PkgConfig::HTTPLIB Threads::Threads)

# grf-view RUN_DIR: the page over a finished run (replay).
add_executable(grf-view grf_view_main.cpp)
target_link_libraries(grf-view PRIVATE grf_view_http grf_app grf_build_flags CLI11::CLI11 spdlog::spdlog)
