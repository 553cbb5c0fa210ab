// The spdlog set-up of every grf-swarm program: one logger on stderr, "[time] [name] level:
// message", at the level of --log-level, else $GRF_LOG_LEVEL, else info. An unknown level is
// an error naming the value and where it came from (spdlog alone would quietly turn it into
// "off"). stdout is left to the programs' results.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <spdlog/common.h>

namespace grf::app {

/// The level names accepted, for --help and messages.
inline constexpr const char* kLogLevelNames = "trace|debug|info|warn|error|critical|off";

class LogLevelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The level named `name` (spdlog's names: trace, debug, info, warn or warning, err or error,
/// critical, off), or nullopt.
std::optional<spdlog::level::level_enum> parseLogLevel(std::string_view name);

/// The level to use: `option` (the --log-level value) when not empty, else `env` (the value of
/// $GRF_LOG_LEVEL, nullptr when unset) when not empty, else info. Throws LogLevelError naming
/// the source and the value: "--log-level: unknown level 'bogus' (trace|...|off)".
spdlog::level::level_enum resolveLogLevel(const std::string& option, const char* env);

/// Makes the default logger: stderr (colours on a terminal; a status line is cleared before
/// each line, status_line.hpp), named `name`, at resolveLogLevel(level, $GRF_LOG_LEVEL).
/// Warnings and errors are flushed at once. Throws LogLevelError.
void setupLogging(const std::string& name, const std::string& level = {});

/// Adds the --log-level option every program has.
inline CLI::Option* addLogLevelOption(CLI::App& app, std::string& level) {
  return app.add_option("--log-level", level, std::string(kLogLevelNames) + " (default $GRF_LOG_LEVEL, else info)");
}

}  // namespace grf::app
