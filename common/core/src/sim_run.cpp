#include "grf/sim_run.hpp"

#include <chrono>

#include "grf/run_recorder.hpp"
#include "grf/simulation.hpp"

namespace grf {

RunSummary runSimulation(const Scenario& scenario, const SimRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RecorderOptions ro;
  ro.out_dir = options.out_dir;
  ro.trajectory = options.trajectory;
  ro.metrics_every = options.metrics_every;
  ro.snapshot_steps = options.snapshot_steps;
  ro.final_snapshot = options.final_snapshot;
  RunRecorder recorder(scenario, ro);

  Simulation sim(scenario, options.threads);
  auto record = [&] {
    recorder.record(sim.state(), sim.metrics());
    if (options.on_step) options.on_step(sim.metrics(), recorder.tracker().minClusters());
  };
  record();
  const std::uint64_t stride = options.metrics_stride > 0 ? options.metrics_stride : 1;
  bool interrupted = false;
  while (sim.state().step < scenario.steps) {
    if (options.stop_at_groups && recorder.tracker().reachedGroups()) break;
    if (options.stop != nullptr && options.stop->load()) {
      interrupted = true;
      break;
    }
    const std::uint64_t next = sim.state().step + 1;
    const bool with_metrics = next % stride == 0 || next == scenario.steps;
    sim.step(with_metrics);
    if (with_metrics) {
      record();
    } else {
      recorder.recordState(sim.state());
    }
  }
  // An interrupted run may end between metrics steps: its summary has the last state's.
  sim.computeMetrics();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunSummary s = recorder.summarize(sim.state(), sim.metrics(), wall, interrupted);
  recorder.finish(s, sim.state(), sim.metrics());
  return s;
}

}  // namespace grf
