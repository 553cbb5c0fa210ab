# security/grf-security (tests/security/grf_security_test.sh): the credentials it makes verify with
# openssl, carry exactly the grants of security/README.md, survive a rerun; bad input exits 2.
add_test(NAME security.credentials
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/grf_security_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(security.credentials PROPERTIES LABELS unit TIMEOUT 120)

# DDS-Security end to end, real processes over loopback (tests/security/secure_access_test.sh):
# outsiders without credentials or with another CA's get nothing and change nothing, an agent's
# identity cannot speak for another robot, least-privilege writers; the run equals grf-sim's.
set(GRF_SECURITY_TEST_ENV
  GRF_BUILD_DIR=${PROJECT_BINARY_DIR}
  GRF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  GRF_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME security.access COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/secure_access_test.sh)
set_tests_properties(security.access PROPERTIES
  ENVIRONMENT "${GRF_SECURITY_TEST_ENV};GRF_TEST_DOMAIN=112" LABELS "system;security" TIMEOUT 300)
# What a secure run puts on the wire (tcpdump in a network namespace of its own): no plain text of
# the run id, where a udp run's capture holds it; outsiders' commands leave the trajectory equal to
# grf-sim's (tests/security/secure_capture_test.sh).
add_test(NAME security.capture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/secure_capture_test.sh)
set_tests_properties(security.capture PROPERTIES
  ENVIRONMENT "${GRF_SECURITY_TEST_ENV};GRF_TEST_DOMAIN=113" LABELS "system;security;netns" TIMEOUT 300
  SKIP_RETURN_CODE 77)
