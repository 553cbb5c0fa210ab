# The view (view/): its DDS-free core and its HTTP server in one process (grf_view_tests), the
# endpoints against a running swarm (view.live_endpoints), and the page in a real browser
# (view.browser_*: Debian's headless Chromium through Selenium; tests/browser).
add_executable(grf_view_tests view_json_test.cpp live_view_test.cpp recorded_run_test.cpp http_endpoint_test.cpp
                              view_server_test.cpp)
target_link_libraries(grf_view_tests PRIVATE grf_view_http grf_view_core grf_build_flags GTest::gtest_main
                                             PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(grf_view_tests PRIVATE GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(grf_view_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
