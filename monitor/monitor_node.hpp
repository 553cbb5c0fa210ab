// grf-monitor: observes the true states (grf/swarm, one sample per step) and computes the swarm metrics every step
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
  double world_wait_s = 10.0;          ///< how long a lost world may take to come back
  /// Onboard agents (grf-agent --onboard), no world: frames from the robots' own grf/state, one
  /// per step of the wall clock (grf/monitor/state_frames.hpp); needs scenario_file; runs until
  /// SIGINT/SIGTERM.
  bool onboard = false;
  /// The live view (view/PROTOCOL.md): "[ADDR:]PORT" to serve it at (empty: none).
  std::string http;
  bool http_control = false;      ///< operator actions allowed through the view (grf/control)
  unsigned http_period_ms = 50;   ///< at most one frame per this many ms to viewers
  unsigned http_max_viewers = 8;  ///< open /events streams
};

/// Runs until the world ends the run (grf/world says so, or a new run id appears) or
/// SIGINT/SIGTERM; outputs are flushed on every way out. A monitor started during a run records
/// from the step it joins at (summary.json: recorded.first_step). A world lost without ending
/// the run is waited for world_wait_s (a restarted world resumes the run), then exit code 3.
/// Returns the exit code.
int runMonitor(const MonitorOptions& options);

}  // namespace grf::monitor
