#include "grf/app/app.hpp"

#include <cstdio>

namespace grf::app {

std::optional<int> startLogging(const std::string& program, const std::string& level, const std::string& logger) {
  try {
    setupLogging(logger.empty() ? program : logger, level);
  } catch (const LogLevelError& e) {
    // As grf::cli::parse reports a bad option: there is no logger to say it with.
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 2;
  }
  return std::nullopt;
}

std::optional<int> start(const std::string& program, const std::string& level, const std::string& logger) {
  if (const auto rc = startLogging(program, level, logger)) return rc;
  installStopSignals();
  return std::nullopt;
}

}  // namespace grf::app
