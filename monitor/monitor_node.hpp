// grf-monitor: observes the true states (grf/pose) and computes the swarm metrics every step
// with the core's MetricsComputer; publishes them on grf/metrics and writes metrics.csv,
// summary.json, scenario.yaml, snapshot.svg and optionally trajectory.csv with the core's
// writers (run_output.hpp): exactly grf-sim's format, from the same code.
#pragma once

#include <string>
#include <vector>

namespace grf::monitor {

struct MonitorOptions {
  std::string out_dir = "out";
  bool trajectory = false;
  std::string scenario_file;           ///< empty: the scenario comes from grf/world
  std::vector<std::string> overrides;  ///< --set
  bool quiet = false;                  ///< no live status line
  double status_lease_s = 1.5;         ///< liveliness lease requested on grf/status
};

/// Runs until the world ends the run (its grf/world writer goes away, or a new run id appears)
/// or SIGINT/SIGTERM; outputs are flushed on every way out. Returns the exit code.
int runMonitor(const MonitorOptions& options);

}  // namespace grf::monitor
