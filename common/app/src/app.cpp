#include "grf/app/app.hpp"

#include <cstdio>
#include <exception>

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

int guardedMain(int argc, char** argv, int (*body)(int, char**)) noexcept {
  const char* program = argc > 0 && argv[0] != nullptr ? argv[0] : "grf";
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: unknown error\n", program);
  }
  return 2;
}

}  // namespace grf::app
