#include "grf/app/logging.hpp"

#include <cstdlib>
#include <memory>
#include <mutex>

#include <spdlog/sinks/ansicolor_sink.h>
#include <spdlog/sinks/sink.h>
#include <spdlog/spdlog.h>

#include "grf/app/status_line.hpp"
#include "terminal.hpp"

namespace grf::app {

namespace {

// stderr with colours on a terminal, as spdlog's own colour sink, but sharing the terminal
// with the status line: the line is erased before a log line and drawn again after it.
class TerminalSink final : public spdlog::sinks::sink {
 public:
  void log(const spdlog::details::log_msg& msg) override {
    std::lock_guard<std::mutex> lock(detail::terminalMutex());
    StatusLine* line = detail::currentStatusLine();
    if (line != nullptr) line->eraseLocked();
    inner_.log(msg);
    if (line != nullptr) line->redrawLocked();
  }
  void flush() override {
    std::lock_guard<std::mutex> lock(detail::terminalMutex());
    inner_.flush();
  }
  void set_pattern(const std::string& pattern) override {
    std::lock_guard<std::mutex> lock(detail::terminalMutex());
    inner_.set_pattern(pattern);
  }
  void set_formatter(std::unique_ptr<spdlog::formatter> formatter) override {
    std::lock_guard<std::mutex> lock(detail::terminalMutex());
    inner_.set_formatter(std::move(formatter));
  }

 private:
  spdlog::sinks::ansicolor_stderr_sink_st inner_;  // locked by terminalMutex()
};

}  // namespace

std::optional<spdlog::level::level_enum> parseLogLevel(std::string_view name) {
  // spdlog's from_str answers "off" for any name it does not know.
  const auto level = spdlog::level::from_str(std::string(name));
  if (level == spdlog::level::off && name != "off") return std::nullopt;
  return level;
}

spdlog::level::level_enum resolveLogLevel(const std::string& option, const char* env) {
  const bool from_option = !option.empty();
  const std::string value = from_option ? option : env != nullptr ? env : "";
  if (value.empty()) return spdlog::level::info;
  if (const auto level = parseLogLevel(value)) return *level;
  throw LogLevelError(std::string(from_option ? "--log-level" : "$GRF_LOG_LEVEL") + ": must be one of " +
                      kLogLevelNames + ", got '" + value + "'");
}

void setupLogging(const std::string& name, const std::string& level) {
  const auto lvl = resolveLogLevel(level, std::getenv("GRF_LOG_LEVEL"));  // throws before any change
  auto logger = std::make_shared<spdlog::logger>(name, std::make_shared<TerminalSink>());
  logger->set_pattern("[%H:%M:%S.%e] [%n] %^%l%$: %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(lvl);
  spdlog::flush_on(spdlog::level::warn);
}

}  // namespace grf::app
