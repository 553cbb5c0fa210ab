// One complete grf-sim run: the simulation, its metrics and its output files. Shared by the
// grf-sim command and by batch experiment runners.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grf/run_output.hpp"
#include "grf/scenario.hpp"

namespace grf {

struct SimRunOptions {
  unsigned threads = 1;
  std::string out_dir;              // empty: write nothing
  bool trajectory = false;          // also write trajectory.csv
  bool stop_at_groups = false;      // end when the cluster count equals the number of groups
  std::uint64_t metrics_every = 1;  // metrics.csv keeps every Nth step (and always the last)
  // Metrics computed only at every Nth step (and the last): the summary's first steps, the
  // stop at the number of groups, metrics.csv and on_step see only those steps. For large
  // swarms, whose metrics cost a serial share of each step; 1 (every step) otherwise.
  std::uint64_t metrics_stride = 1;
  std::vector<std::uint64_t> snapshot_steps;  // also write snapshot-<step>.svg at these steps
  bool final_snapshot = true;                 // write snapshot.svg of the final state
  const std::atomic<bool>* stop = nullptr;    // set (e.g. by SIGINT) to end early, outputs kept
  // Called after every step whose metrics were computed, with them and the run's minimum so far.
  std::function<void(const SwarmMetrics&, int min_clusters)> on_step;
};

// Runs scenario.steps steps (or fewer, see options) and writes metrics.csv, summary.json,
// scenario.yaml, snapshot.svg (final state) and optionally trajectory.csv into out_dir.
RunSummary runSimulation(const Scenario& scenario, const SimRunOptions& options);

}  // namespace grf
