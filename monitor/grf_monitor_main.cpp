// grf-monitor: the metrics of a distributed run, every step (architecture.md). Command line
// parsed here; the monitor itself is grf::monitor::runMonitor (monitor_node.cpp).
#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "grf/dds/process.hpp"
#include "grf/install_paths.hpp"
#include "monitor_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"grf-monitor: swarm metrics of a distributed run, live, published and written as grf-sim does"};
  app.set_version_flag("--version", grf::versionLine("grf-monitor"));
  grf::monitor::MonitorOptions o;
  std::string log_level;
  app.add_option("--out", o.out_dir, "Output directory (metrics.csv, summary.json, ...; default out)");
  app.add_flag("--trajectory", o.trajectory, "Also write trajectory.csv");
  app.add_option("--scenario", o.scenario_file, "Scenario YAML file (default: the one the world publishes on grf/world)")
      ->check(CLI::ExistingFile);
  app.add_option("--set", o.overrides, "Override one scenario key: --set run.domain=7");
  app.add_flag("-q,--quiet", o.quiet, "No live status line");
  app.add_option("--status-lease-s", o.status_lease_s, "Liveliness lease requested on grf/status")
      ->check(CLI::PositiveNumber);
  app.add_option("--world-wait-s", o.world_wait_s,
                 "How long a lost world (killed, cut off) may take to come back before the monitor ends (exit 3)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error|off (default $GRF_LOG_LEVEL or info)");
  CLI11_PARSE(app, argc, argv);

  grf::dds::setupLogging("grf-monitor", log_level);
  grf::dds::installStopSignals();
  try {
    return grf::monitor::runMonitor(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
