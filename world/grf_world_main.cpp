// grf-world: the world process of a distributed run (architecture.md). Command line parsed
// here; the run itself is grf::world::runWorld (world_node.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/controller.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"
#include "world_node.hpp"

namespace {

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-world";
  CLI::App app{"grf-world: integrates the swarm and emulates its sensing over DDS (lock-step or real time)"};
  app.footer(
      "Exit code: 0 the run is done, 2 bad arguments, scenario or setup, 130 or 143 stopped by SIGINT or\n"
      "SIGTERM.");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string scenario_path, mode, log_level;
  std::vector<std::string> overrides;
  std::uint64_t seed = 0, steps = 0;
  double rate = 0.0;
  grf::world::WorldOptions options;
  app.add_option("scenario", scenario_path, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  auto* mode_opt =
      app.add_option("--mode", mode, "Run mode (overrides run.mode)")->check(CLI::IsMember(grf::runModeNames()));
  auto* rate_opt =
      app.add_option("--rate", rate, "Real-time tick rate in Hz (overrides run.rate_hz)")->check(CLI::PositiveNumber);
  auto* seed_opt = grf::cli::addCount(app, "--seed", seed, "Run seed (overrides the scenario's)");
  auto* steps_opt = grf::cli::addCount(app, "--steps", steps, "Number of steps (overrides the scenario's)");
  app.add_option("--set", overrides, "Override one scenario key: --set run.domain=7");
  app.add_option("--run-id", options.run_id, "Run id published in grf/world (default <name>-<seed>-<pid>)");
  app.add_option("--wait-agents-s", options.wait_agents_s,
                 "Seconds to wait for every agent (and the monitor) before starting anyway")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--monitor", options.monitor, "Lock-step: wait for the monitor's metrics of every step");
  app.add_option("--status-lease-s", options.status_lease_s, "Liveliness lease of grf/status (as the agents use)")
      ->check(CLI::PositiveNumber);
  app.add_flag("-q,--quiet", options.quiet, "No progress log");
  app.add_option("--report", options.report,
                 "Write the run's report (counters; bridge runs: poses, safety stops, latency) to this JSON file");
  app.add_option("--checkpoint", options.checkpoint,
                 "Save the state here every step; a world restarted with the same --run-id resumes from it");
  app.add_option("--crash-after-checkpoint", options.crash_after_checkpoint,
                 "Fault injection (restart tests): die right after saving the checkpoint of this step, before its "
                 "samples go out")
      ->check(CLI::PositiveNumber);
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    if (*mode_opt) overrides.push_back("run.mode=" + mode);
    if (*rate_opt) overrides.push_back(fmt::format("run.rate_hz={}", rate));
    if (*seed_opt) overrides.push_back("seed=" + std::to_string(seed));
    if (*steps_opt) overrides.push_back("steps=" + std::to_string(steps));
    const grf::Scenario scenario = grf::loadScenario(scenario_path, overrides);
    grf::checkDistributedController(scenario);  // what only grf-sim can run
    grf::world::runWorld(scenario, options);
    return grf::app::exitCode();  // 130 after SIGINT, 143 after SIGTERM
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
