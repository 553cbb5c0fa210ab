// grf-monitor: the metrics of a distributed run, every step (architecture.md). Command line
// parsed here; the monitor itself is grf::monitor::runMonitor (monitor_node.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "monitor_node.hpp"

namespace {

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-monitor";
  CLI::App app{"grf-monitor: swarm metrics of a distributed run, live, published and written as grf-sim does"};
  app.footer(
      "Exit code: 0 the run ended, 2 bad arguments, scenario or outputs, 3 the world was lost (--world-wait-s)\n"
      "or sent nothing, 130 or 143 stopped by SIGINT or SIGTERM (what was recorded is written).");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  grf::monitor::MonitorOptions o;
  std::string log_level;
  app.add_option("--out", o.out_dir, "Output directory (metrics.csv, summary.json, ...; default out)");
  app.add_flag("--trajectory", o.trajectory, "Also write trajectory.csv");
  app.add_option("--scenario", o.scenario_file,
                 "Scenario YAML file (default: the one the world publishes on grf/world)")
      ->check(CLI::ExistingFile);
  app.add_flag("--onboard", o.onboard,
               "Onboard agents (grf-agent --onboard), no world: record the robots' own grf/state, one frame per "
               "step of the wall clock, until stopped (needs --scenario and a clock in sync with the robots')");
  app.add_option("--http", o.http,
                 "Serve the live view at [ADDRESS:]PORT (address default 127.0.0.1; 0.0.0.0 for every interface)");
  app.add_flag("--http-control", o.http_control,
               "Allow operator actions from the view: pause, resume, halt or release a robot, end the run "
               "(published on grf/control; the view is read-only without it)");
  app.add_option("--http-period-ms", o.http_period_ms, "At most one frame per this many ms to viewers (default 50)")
      ->check(CLI::Range(1u, 60000u));
  app.add_option("--http-max-viewers", o.http_max_viewers, "Open live streams allowed at once (default 8)")
      ->check(CLI::Range(1u, 256u));
  app.add_option("--set", o.overrides, "Override one scenario key: --set run.domain=7");
  app.add_flag("-q,--quiet", o.quiet, "No live status line");
  app.add_option("--status-lease-s", o.status_lease_s, "Liveliness lease requested on grf/status")
      ->check(CLI::PositiveNumber);
  app.add_option("--world-wait-s", o.world_wait_s,
                 "How long a lost world (killed, cut off) may take to come back before the monitor ends (exit 3)")
      ->check(CLI::NonNegativeNumber);
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    return grf::app::exitCode(grf::monitor::runMonitor(o));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
