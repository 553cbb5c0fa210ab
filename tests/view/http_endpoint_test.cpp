// --http [ADDR:]PORT (grf/view/http_endpoint.hpp).
#include <gtest/gtest.h>

#include <stdexcept>

#include "grf/view/http_endpoint.hpp"

namespace grf::view {
namespace {

TEST(HttpEndpoint, PortAloneBindsLoopback) {
  const HttpEndpoint e = parseHttpEndpoint("8080");
  EXPECT_EQ(e.address, "127.0.0.1");
  EXPECT_EQ(e.port, 8080);
  EXPECT_EQ(e.url(8080), "http://127.0.0.1:8080/");
}

TEST(HttpEndpoint, AddressAndPort) {
  HttpEndpoint e = parseHttpEndpoint("0.0.0.0:9000");
  EXPECT_EQ(e.address, "0.0.0.0");
  EXPECT_EQ(e.port, 9000);
  EXPECT_EQ(e.url(9000), "http://127.0.0.1:9000/");  // where this host answers
  e = parseHttpEndpoint("[::1]:0");
  EXPECT_EQ(e.address, "::1");
  EXPECT_EQ(e.port, 0);
  EXPECT_EQ(e.url(4242), "http://[::1]:4242/");
}

TEST(HttpEndpoint, BadTextNamesTheOptionAndTheText) {
  for (const char* bad : {"", "http", "70000", "1.2.3.4:", ":80", "[::1]80", "80x"}) {
    try {
      parseHttpEndpoint(bad, "--http");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--http '" + std::string(bad) + "'"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace grf::view
