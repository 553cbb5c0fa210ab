#include "grf/view/http_endpoint.hpp"

#include <charconv>
#include <stdexcept>

namespace grf::view {

std::string HttpEndpoint::url(std::uint16_t bound_port) const {
  std::string host = address == "0.0.0.0" ? "127.0.0.1" : address == "::" ? "::1" : address;
  if (host.find(':') != std::string::npos) host = "[" + host + "]";
  return "http://" + host + ":" + std::to_string(bound_port) + "/";
}

HttpEndpoint parseHttpEndpoint(std::string_view text, std::string_view option) {
  auto fail = [&](const std::string& why) {
    return std::invalid_argument(std::string(option) + " '" + std::string(text) + "': " + why +
                                 " (expected [ADDRESS:]PORT, e.g. 8080 or 0.0.0.0:8080)");
  };
  HttpEndpoint e;
  std::string_view port = text;
  if (!text.empty() && text.front() == '[') {  // [IPv6]:PORT
    const std::size_t close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      throw fail("an IPv6 address is written [ADDRESS]:PORT");
    }
    e.address = std::string(text.substr(1, close - 1));
    port = text.substr(close + 2);
  } else if (const std::size_t colon = text.rfind(':'); colon != std::string_view::npos) {
    e.address = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
  }
  if (e.address.empty()) throw fail("the address is empty");
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535) {
    throw fail("the port must be a number from 0 to 65535");
  }
  e.port = static_cast<std::uint16_t>(value);
  return e;
}

}  // namespace grf::view
