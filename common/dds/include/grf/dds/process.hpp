#pragma once
// What every grf-swarm DDS process shares: SIGINT/SIGTERM turned into a stop flag, and the
// spdlog logger (stderr, named after the process).

#include <atomic>
#include <string>

namespace grf::dds {

/// Installs SIGINT and SIGTERM handlers that set the stop flag (and nothing else).
void installStopSignals();
bool stopRequested();
const std::atomic<bool>& stopFlag();
/// Which signal stopped the process (0 if none).
int stopSignal();

/// The default spdlog logger writes to stderr as "[name] level: message".
/// `level`: trace | debug | info | warn | error | off. Honours $GRF_LOG_LEVEL when `level` is empty.
void setupLogging(const std::string& name, const std::string& level = {});

}  // namespace grf::dds
