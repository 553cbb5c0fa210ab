// Stop signals of every grf-swarm program: SIGINT and SIGTERM set a flag (and remember which
// signal it was); the program finishes what it was doing, writes its outputs and exits with
// 128 + the signal (130 for Ctrl-C, 143 for SIGTERM), as a shell reports a process it stopped.
#pragma once

#include <atomic>

namespace grf::app {

/// Installs SIGINT and SIGTERM handlers that set the stop flag and nothing else. Without
/// SA_RESTART, so a blocking call returns early (EINTR) and the program looks at the flag.
void installStopSignals();

bool stopRequested();
/// The flag itself, for loops that take a `const std::atomic<bool>*` (grf::runSimulation,
/// grf::experiments::runBatch).
const std::atomic<bool>& stopFlag();
/// The signal that asked for the stop (the first one), or 0.
int stopSignal();

/// The exit code of a program that would otherwise return `code`: an error (non-zero) is kept;
/// else 128 + the stop signal when one came, else 0.
int exitCode(int code = 0);

}  // namespace grf::app
