// grf-robot-emu: emulated robots on the ROS 2 wire (emulator_node.hpp). Command line parsed
// here; the emulation itself is grf::emulator::runEmulator.
#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "emulator_node.hpp"
#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"

namespace {

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-robot-emu";
  CLI::App app{
      "grf-robot-emu: emulated robots that speak ROS 2 on the wire (Twist in on <ns>/cmd_vel, pose out as motion "
      "capture would publish it), for grf-world --mode bridge and onboard agents"};
  app.footer(
      "Exit code: 0 stopped by --duration-s, 2 bad arguments, scenario or setup, 130 or 143 stopped by SIGINT "
      "or SIGTERM.");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string scenario_path, log_level, ids;
  std::vector<std::string> overrides;
  grf::emulator::EmulatorOptions options;
  app.add_option("scenario", scenario_path, "Scenario YAML file (robots.* and emulator.* keys)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override one scenario key: --set emulator.latency_s=0.02");
  grf::cli::addCountRange(app, "--ids", ids, "Emulate only these robot ids: N or FIRST-LAST (default: all)",
                          UINT32_MAX);
  app.add_option("--trajectory", options.trajectory, "Write the true poses to this CSV file");
  app.add_option("--trajectory-period-s", options.trajectory_period_s, "Seconds between trajectory rows")
      ->check(CLI::PositiveNumber);
  app.add_option("--duration-s", options.duration_s, "Stop after this many seconds (default: until SIGINT)")
      ->check(CLI::NonNegativeNumber);
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    const grf::Scenario scenario = grf::loadScenario(scenario_path, overrides);
    if (!ids.empty()) {
      const auto [first, last] = grf::cli::parseCountRange(ids, UINT32_MAX).value;
      for (std::uint64_t i = first; i <= last; ++i) options.ids.push_back(static_cast<std::uint32_t>(i));
    }
    grf::emulator::runEmulator(scenario, options);
    return grf::app::exitCode();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
