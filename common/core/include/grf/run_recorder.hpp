#pragma once
// The outputs of one run, as grf-sim and grf-monitor both write them (architecture.md,
// "Outputs of a run"): scenario.yaml at the start; metrics.csv, trajectory.csv and snapshots
// step by step; summary.json and snapshot.svg at the end; and the one summary line. One
// implementation, so the two programs' outputs cannot drift apart.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "grf/metrics.hpp"
#include "grf/run_output.hpp"
#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf {

struct RecorderOptions {
  std::string out_dir;              ///< empty: nothing is written
  bool trajectory = false;          ///< also write trajectory.csv
  bool stale_column = false;        ///< trajectory.csv has the `stale` column (real-time runs the monitor records)
  std::uint64_t metrics_every = 1;  ///< metrics.csv keeps every Nth step (and always the last)
  std::vector<std::uint64_t> snapshot_steps;  ///< also write snapshot-<step>.svg at these steps
  bool final_snapshot = true;                 ///< write snapshot.svg of the final state
  bool recording = false;  ///< summary.json says what was recorded (a monitor's view of a distributed run)
};

class RunRecorder {
 public:
  /// Creates out_dir and writes scenario.yaml. Throws on I/O errors (naming the file).
  RunRecorder(const Scenario& scenario, RecorderOptions options);

  /// One step's state and metrics; `stale` (by robot id, optional): poses not updated at this
  /// step (a lost sample), counted in the recording and marked in trajectory.csv.
  void record(const SwarmState& state, const SwarmMetrics& metrics, const std::vector<bool>* stale = nullptr);
  /// A step whose metrics were not computed (SimRunOptions::metrics_stride): its trajectory
  /// rows and snapshot only.
  void recordState(const SwarmState& state);

  const RunTracker& tracker() const { return tracker_; }
  /// Steps recorded so far.
  std::uint64_t recorded() const { return recorded_; }

  /// The run's summary: `final_state` and `final_metrics` are those of the last step
  /// recorded; `rejected_samples` (recordings only) what the recorder's input rejected.
  RunSummary summarize(const SwarmState& final_state, const SwarmMetrics& final_metrics, double wall_s,
                       bool interrupted, std::uint64_t rejected_samples = 0) const;
  /// Writes the last metrics row (when metrics_every skipped it), flushes, and writes
  /// summary.json and snapshot.svg. Throws on I/O errors (naming the file).
  void finish(const RunSummary& summary, const SwarmState& final_state, const SwarmMetrics& final_metrics);

 private:
  void writeState(const SwarmState& state, const std::vector<bool>* stale);

  const Scenario& scenario_;
  RecorderOptions options_;
  std::filesystem::path dir_;
  std::unique_ptr<MetricsCsvWriter> metrics_csv_;
  std::unique_ptr<TrajectoryCsvWriter> trajectory_csv_;
  RunTracker tracker_;
  std::uint64_t recorded_ = 0;
  std::uint64_t last_written_ = ~std::uint64_t{0};  // step of the last metrics.csv row
  RunSummary::Recording recording_;
};

/// "default seed 1: 2000 steps, 40 robots, 4 groups, min clusters 4, groups reached at step
/// 512, 1.20 s" and, `with_speed`, the robot-steps per second; " [interrupted]" last.
std::string summaryLine(const RunSummary& s, bool with_speed);

}  // namespace grf
