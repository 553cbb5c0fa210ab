// The application layer of every grf-swarm program (grf_app, DDS-free): stop signals, logging
// set-up, the terminal status line. A main parses its command line, then calls start().
#pragma once

#include <optional>
#include <string>

#include "grf/app/logging.hpp"
#include "grf/app/signals.hpp"
#include "grf/app/status_line.hpp"

namespace grf::app {

/// setupLogging(logger or program, level): nullopt to go on; 2 (the exit code of bad usage, as
/// grf::cli::parse) after printing "<program>: <what is wrong>" to stderr when the level is
/// unknown.
std::optional<int> startLogging(const std::string& program, const std::string& level = {},
                                const std::string& logger = {});

/// startLogging(), then installStopSignals(): what a main does once its command line is parsed.
std::optional<int> start(const std::string& program, const std::string& level = {}, const std::string& logger = {});

/// Runs a program's body: what it does not handle itself (a failed allocation, a logger that
/// cannot be made) is reported as "<argv[0]>: <what>" with exit code 2, never an abort. Every
/// main is `return grf::app::guardedMain(argc, argv, run);`.
int guardedMain(int argc, char** argv, int (*body)(int, char**)) noexcept;

}  // namespace grf::app
