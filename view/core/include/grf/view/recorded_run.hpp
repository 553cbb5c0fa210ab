#pragma once
// A finished run read back for replay (grf-view RUN_DIR): its scenario.yaml, trajectory.csv and
// metrics.csv, as grf-sim and grf-monitor write them. Every problem is an error naming the file
// and the line.

#include <cstdint>
#include <string>
#include <vector>

#include "grf/scenario.hpp"

namespace grf::view {

class RecordedRun {
 public:
  /// Reads RUN_DIR/scenario.yaml, RUN_DIR/trajectory.csv and RUN_DIR/metrics.csv; throws
  /// std::runtime_error (or ScenarioError) naming the file, the line and what is wrong.
  static RecordedRun load(const std::string& dir);

  const Scenario& scenario() const { return scenario_; }
  const std::string& metricsCsv() const { return metrics_csv_; }
  std::size_t frameCount() const { return steps_.size(); }
  std::uint64_t firstStep() const { return steps_.front(); }
  std::uint64_t lastStep() const { return steps_.back(); }
  /// The smallest step between two frames of the trajectory (1 unless it was thinned).
  std::uint64_t stride() const { return stride_; }
  std::uint32_t robots() const { return robots_; }

  /// {"frames":[...]}: the frames of steps from, from + stride, ... that the trajectory has, at
  /// most `count` of them.
  std::string framesJson(std::uint64_t from, std::uint32_t count, std::uint64_t stride) const;
  /// One frame object (view_json.hpp), by index.
  void appendFrame(std::string& out, std::size_t index) const;

 private:
  Scenario scenario_;
  std::string metrics_csv_;
  std::uint32_t robots_ = 0;
  std::uint64_t stride_ = 1;
  bool with_stale_ = false;
  std::vector<std::uint64_t> steps_;
  std::vector<float> values_;        // per frame, per robot: x, y, vx, vy
  std::vector<std::uint8_t> stale_;  // per frame, per robot (with_stale_ only)
};

}  // namespace grf::view
