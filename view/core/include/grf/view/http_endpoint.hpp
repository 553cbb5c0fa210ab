#pragma once
// Where a view is served: "--http [ADDR:]PORT" (grf-monitor, grf-launch, grf-view). The
// address defaults to 127.0.0.1: a swarm's view is not offered to the network unless asked.

#include <cstdint>
#include <string>
#include <string_view>

namespace grf::view {

struct HttpEndpoint {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: any free port (the server says which)

  /// "http://ADDR:PORT/" (an address of 0.0.0.0 is shown as 127.0.0.1, where this host answers).
  std::string url(std::uint16_t bound_port) const;
};

/// "8080", "0.0.0.0:8080", "[::1]:8080"; throws std::invalid_argument naming `option` and the text.
HttpEndpoint parseHttpEndpoint(std::string_view text, std::string_view option = "--http");

}  // namespace grf::view
