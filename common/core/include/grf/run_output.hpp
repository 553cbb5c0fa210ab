// The outputs of a run, written identically by grf-sim and grf-monitor (architecture.md,
// "Outputs of a run"): metrics.csv, summary.json, trajectory.csv.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "grf/metrics.hpp"
#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf {

// Shortest decimal form that reads back to the same double.
std::string formatDouble(double v);

/// The header line of metrics.csv for `groups` groups (with its newline), and one row: the one
/// format of the file, of grf-monitor's GET /metrics.csv and of what grf-view reads back.
std::string metricsCsvHeader(std::uint32_t groups);
void appendMetricsCsvRow(std::string& out, const SwarmMetrics& m, std::uint32_t groups);

class MetricsCsvWriter {
 public:
  MetricsCsvWriter(const std::string& path, std::uint32_t groups);
  ~MetricsCsvWriter();
  MetricsCsvWriter(const MetricsCsvWriter&) = delete;
  MetricsCsvWriter& operator=(const MetricsCsvWriter&) = delete;
  void write(const SwarmMetrics& m);
  void flush();

 private:
  std::FILE* f_;
  std::uint32_t groups_;
  std::string path_;  // for error messages
  std::string row_;   // reused row buffer
};

class TrajectoryCsvWriter {
 public:
  /// `with_stale`: a last column `stale` (1: the pose was not updated at that step, a lost
  /// sample; real-time runs recorded by the monitor). grf-sim and lock-step runs have none.
  explicit TrajectoryCsvWriter(const std::string& path, bool with_stale = false);
  ~TrajectoryCsvWriter();
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;
  /// `stale` (by robot id) is read only when the file has the column.
  void write(const SwarmState& s, const std::vector<bool>* stale = nullptr);
  void flush();

 private:
  std::FILE* f_;
  bool with_stale_;
  std::string path_;  // for error messages
  std::string line_;  // reused text of one step (all robots), written with one fwrite
};

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint64_t steps = 0;  // steps actually run
  std::uint32_t robots = 0;
  std::uint32_t groups = 0;
  int min_clusters = 0;
  std::optional<std::uint64_t> first_step_at_min;
  std::optional<std::uint64_t> first_step_at_groups;
  SwarmMetrics final_metrics;
  double wall_s = 0.0;
  double robot_steps_per_s = 0.0;
  bool interrupted = false;
  std::string controller = "grf";
  /// What a monitor saw of a distributed run (absent from grf-sim's summary).
  struct Recording {
    std::uint64_t first_step = 0;     ///< the first step it recorded (> 0: it joined late)
    std::uint64_t missing_poses = 0;  ///< robot-steps recorded from an older (stale) pose
    std::uint64_t stale_steps = 0;    ///< steps with at least one stale pose
    std::uint64_t rejected_samples = 0;
  };
  std::optional<Recording> recording;
};

void writeSummaryJson(const std::string& path, const RunSummary& s);
/// summary.json read back (the launcher reports its children's run). Throws naming the file
/// and the key on a missing file, bad JSON or a missing key.
RunSummary readSummaryJson(const std::string& path);

// An SVG picture of the swarm coloured by group, with the arena and its obstacles.
void writeSnapshotSvg(const std::string& path, const SwarmState& s, const Scenario& scenario);

}  // namespace grf
