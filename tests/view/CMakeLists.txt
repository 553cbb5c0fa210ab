# The view (view/): its DDS-free core and its HTTP server in one process (grf_view_tests), the
# endpoints against a running swarm (view.live_endpoints), and the page in a real browser
# (view.browser_*: Debian's headless Chromium through Selenium; tests/browser).
add_executable(grf_view_tests view_json_test.cpp live_view_test.cpp recorded_run_test.cpp http_endpoint_test.cpp
                              view_server_test.cpp)
target_link_libraries(grf_view_tests PRIVATE grf_view_http grf_view_core grf_build_flags GTest::gtest_main
                                             PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(grf_view_tests PRIVATE GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(grf_view_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Against a running swarm: grf-launch with --http.
add_executable(grf_view_live_test live_endpoints_test.cpp)
target_link_libraries(grf_view_live_test PRIVATE grf_build_flags GTest::gtest_main PkgConfig::HTTPLIB
                                                 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(grf_view_live_test PRIVATE GRF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRF_BINARY_DIR="${PROJECT_BINARY_DIR}" GRF_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
# In real time (domain 108, port 18100) and in lock-step (domain 111, port 18103).
add_test(NAME view.live_endpoints COMMAND grf_view_live_test)
set_tests_properties(view.live_endpoints PROPERTIES LABELS "system;view" TIMEOUT 300
  ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds")
add_test(NAME view.live_endpoints_lockstep COMMAND grf_view_live_test)
set_tests_properties(view.live_endpoints_lockstep PROPERTIES LABELS "system;view" TIMEOUT 300
  ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds;GRF_VIEW_TEST_MODE=lockstep;GRF_VIEW_TEST_PORT=18103;GRF_VIEW_TEST_DOMAIN=111")

# The page in a real browser: Debian's headless Chromium through Selenium (tests/browser), run
# with Debian's Python, which has python3-selenium (deploy/setup.sh --tests installs them).
foreach(mode live replay)
  add_test(NAME view.browser_${mode}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/browser/browser_test.py ${mode}
                   --bin-dir ${PROJECT_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work/browser_${mode} --domain 109
                   --port $<IF:$<STREQUAL:${mode},live>,18101,18102>)
  set_tests_properties(view.browser_${mode} PROPERTIES LABELS "system;view;browser" TIMEOUT 300
                       ENVIRONMENT "GRF_FASTDDS_PROFILES=${PROJECT_SOURCE_DIR}/deploy/fastdds")
endforeach()
