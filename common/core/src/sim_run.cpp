#include "grf/sim_run.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "grf/metrics.hpp"
#include "grf/simulation.hpp"

namespace grf {

RunSummary runSimulation(const Scenario& scenario, const SimRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<MetricsCsvWriter> metrics_csv;
  std::unique_ptr<TrajectoryCsvWriter> trajectory_csv;
  const std::filesystem::path dir(options.out_dir);
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "scenario.yaml") << scenarioToYaml(scenario);
    metrics_csv = std::make_unique<MetricsCsvWriter>((dir / "metrics.csv").string(), scenario.groupCount());
    if (options.trajectory) trajectory_csv = std::make_unique<TrajectoryCsvWriter>((dir / "trajectory.csv").string());
  }

  Simulation sim(scenario, options.threads);
  RunTracker tracker(scenario.groupCount());
  const std::uint64_t every = options.metrics_every > 0 ? options.metrics_every : 1;
  std::uint64_t last_written = ~std::uint64_t{0};
  auto record = [&] {
    const SwarmMetrics& m = sim.metrics();
    tracker.add(m);
    if (metrics_csv && m.step % every == 0) {
      metrics_csv->write(m);
      last_written = m.step;
    }
    if (trajectory_csv) trajectory_csv->write(sim.state());
    if (!options.out_dir.empty() &&
        std::find(options.snapshot_steps.begin(), options.snapshot_steps.end(), m.step) != options.snapshot_steps.end())
      writeSnapshotSvg((dir / ("snapshot-" + std::to_string(m.step) + ".svg")).string(), sim.state(), scenario);
    if (options.on_step) options.on_step(m, tracker.minClusters());
  };
  record();
  bool interrupted = false;
  while (sim.state().step < scenario.steps) {
    if (options.stop_at_groups && tracker.reachedGroups()) break;
    if (options.stop != nullptr && options.stop->load()) {
      interrupted = true;
      break;
    }
    sim.step();
    record();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  RunSummary s;
  s.scenario = scenario.name;
  s.seed = scenario.seed;
  s.steps = sim.state().step;
  s.robots = scenario.robotCount();
  s.groups = scenario.groupCount();
  s.min_clusters = tracker.minClusters();
  s.first_step_at_min = tracker.firstStepAtMin();
  s.first_step_at_groups = tracker.firstStepAtGroups();
  s.final_metrics = sim.metrics();
  s.wall_s = wall;
  s.robot_steps_per_s = wall > 0.0 ? static_cast<double>(s.steps) * s.robots / wall : 0.0;
  s.interrupted = interrupted;
  s.controller = controllerName(scenario.controller);
  if (metrics_csv && last_written != sim.metrics().step) metrics_csv->write(sim.metrics());  // the last step
  if (!options.out_dir.empty()) {
    if (metrics_csv) metrics_csv->flush();
    if (trajectory_csv) trajectory_csv->flush();
    writeSummaryJson((dir / "summary.json").string(), s);
    if (options.final_snapshot) writeSnapshotSvg((dir / "snapshot.svg").string(), sim.state(), scenario);
  }
  return s;
}

}  // namespace grf
