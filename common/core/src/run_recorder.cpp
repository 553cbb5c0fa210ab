#include "grf/run_recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace grf {

RunRecorder::RunRecorder(const Scenario& scenario, RecorderOptions options)
    : scenario_(scenario), options_(std::move(options)), tracker_(scenario.groupCount()) {
  if (options_.metrics_every == 0) options_.metrics_every = 1;
  if (options_.out_dir.empty()) return;
  dir_ = options_.out_dir;
  std::filesystem::create_directories(dir_);
  std::ofstream(dir_ / "scenario.yaml") << scenarioToYaml(scenario);
  metrics_csv_ = std::make_unique<MetricsCsvWriter>((dir_ / "metrics.csv").string(), scenario.groupCount());
  if (options_.trajectory) {
    trajectory_csv_ = std::make_unique<TrajectoryCsvWriter>((dir_ / "trajectory.csv").string(), options_.stale_column);
  }
}

void RunRecorder::record(const SwarmState& state, const SwarmMetrics& metrics, const std::vector<bool>* stale) {
  if (recorded_ == 0) recording_.first_step = state.step;
  ++recorded_;
  if (stale) {
    const auto n = static_cast<std::uint64_t>(std::count(stale->begin(), stale->end(), true));
    recording_.missing_poses += n;
    recording_.stale_steps += n > 0 ? 1 : 0;
  }
  tracker_.add(metrics);
  if (metrics_csv_ && metrics.step % options_.metrics_every == 0) {
    metrics_csv_->write(metrics);
    last_written_ = metrics.step;
  }
  writeState(state, stale);
}

void RunRecorder::recordState(const SwarmState& state) {
  if (recorded_ == 0) recording_.first_step = state.step;
  ++recorded_;
  writeState(state, nullptr);
}

void RunRecorder::writeState(const SwarmState& state, const std::vector<bool>* stale) {
  if (trajectory_csv_) trajectory_csv_->write(state, stale);
  if (!dir_.empty() && std::find(options_.snapshot_steps.begin(), options_.snapshot_steps.end(), state.step) !=
                           options_.snapshot_steps.end()) {
    writeSnapshotSvg((dir_ / ("snapshot-" + std::to_string(state.step) + ".svg")).string(), state, scenario_);
  }
}

RunSummary RunRecorder::summarize(const SwarmState& final_state, const SwarmMetrics& final_metrics, double wall_s,
                                  bool interrupted, std::uint64_t rejected_samples) const {
  RunSummary s;
  s.scenario = scenario_.name;
  s.seed = scenario_.seed;
  s.steps = final_state.step;
  s.robots = scenario_.robotCount();
  s.groups = scenario_.groupCount();
  s.min_clusters = tracker_.minClusters();
  s.first_step_at_min = tracker_.firstStepAtMin();
  s.first_step_at_groups = tracker_.firstStepAtGroups();
  s.final_metrics = final_metrics;
  s.wall_s = wall_s;
  s.robot_steps_per_s = wall_s > 0.0 ? static_cast<double>(s.steps) * s.robots / wall_s : 0.0;
  s.interrupted = interrupted;
  s.controller = controllerName(scenario_.controller);
  if (options_.recording) {
    s.recording = recording_;
    s.recording->rejected_samples = rejected_samples;
  }
  return s;
}

void RunRecorder::finish(const RunSummary& summary, const SwarmState& final_state, const SwarmMetrics& final_metrics) {
  if (metrics_csv_ && recorded_ > 0 && last_written_ != final_metrics.step) metrics_csv_->write(final_metrics);
  if (dir_.empty()) return;
  if (metrics_csv_) metrics_csv_->flush();
  if (trajectory_csv_) trajectory_csv_->flush();
  writeSummaryJson((dir_ / "summary.json").string(), summary);
  if (options_.final_snapshot && recorded_ > 0)
    writeSnapshotSvg((dir_ / "snapshot.svg").string(), final_state, scenario_);
}

std::string summaryLine(const RunSummary& s, bool with_speed) {
  char buf[512];
  std::string line;
  std::snprintf(buf, sizeof buf, "%s seed %llu: %llu steps, %u robots, %u groups, min clusters %d", s.scenario.c_str(),
                static_cast<unsigned long long>(s.seed), static_cast<unsigned long long>(s.steps), s.robots, s.groups,
                s.min_clusters);
  line += buf;
  if (s.first_step_at_groups) {
    std::snprintf(buf, sizeof buf, ", groups reached at step %llu",
                  static_cast<unsigned long long>(*s.first_step_at_groups));
    line += buf;
  }
  if (with_speed) {
    std::snprintf(buf, sizeof buf, ", %.2f s, %.3g robot-steps/s (%.3f us per robot-step)", s.wall_s,
                  s.robot_steps_per_s, s.robot_steps_per_s > 0 ? 1e6 / s.robot_steps_per_s : 0.0);
  } else {
    std::snprintf(buf, sizeof buf, ", %.2f s", s.wall_s);
  }
  line += buf;
  if (s.interrupted) line += " [interrupted]";
  return line;
}

}  // namespace grf
