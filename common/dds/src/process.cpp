#include "grf/dds/process.hpp"

#include <csignal>
#include <cstdlib>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace grf::dds {

namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void onStopSignal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}
}  // namespace

void installStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return early
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return g_stop.load(); }
const std::atomic<bool>& stopFlag() { return g_stop; }
int stopSignal() { return g_signal.load(); }

void setupLogging(const std::string& name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("[%H:%M:%S.%e] [%n] %^%l%$: %v");
  spdlog::set_default_logger(logger);
  std::string lvl = level;
  if (lvl.empty()) {
    const char* env = std::getenv("GRF_LOG_LEVEL");
    lvl = env != nullptr ? env : "info";
  }
  spdlog::set_level(spdlog::level::from_str(lvl));
  spdlog::flush_on(spdlog::level::warn);
}

}  // namespace grf::dds
