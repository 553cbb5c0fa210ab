// grf-sim: a whole GRF run in one process, no DDS. Command line parsed here; the run itself
// is grf::runSimulation. The summary line goes to stdout; progress and errors to stderr.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "grf/run_recorder.hpp"
#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"

namespace {

// The progress of the run on the terminal's status line.
class Progress {
 public:
  Progress(std::uint64_t total, bool wanted) : total_(total), line_(wanted), start_(Clock::now()) {}
  void update(const grf::SwarmMetrics& m, int min_clusters) {
    if (!line_.due() && m.step != total_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(m.step) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - m.step) / rate : 0.0;
    line_.show(fmt::format("step {}/{}  clusters {} (min {})  cohesion {:.3f}  {:.0f} steps/s  {:.1f} s left", m.step,
                           total_, m.clusters, min_clusters, m.cohesion, rate, left));
  }
  void finish() { line_.clear(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  grf::app::StatusLine line_;
  Clock::time_point start_;
};

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-sim";
  CLI::App app{"grf-sim: run a GRF swarm scenario in one process (no DDS)"};
  app.footer(
      "Exit code: 0 the run is done, 2 bad arguments or scenario, 130 or 143 stopped by SIGINT or SIGTERM\n"
      "(what was run so far is written).");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string scenario_path, log_level;
  std::vector<std::string> overrides;
  std::uint64_t seed = 0, steps = 0;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  grf::SimRunOptions options;
  options.out_dir = "out";
  app.add_option("scenario", scenario_path, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  auto* seed_opt = grf::cli::addCount(app, "--seed", seed, "Run seed (overrides the scenario's)");
  auto* steps_opt = grf::cli::addCount(app, "--steps", steps, "Number of steps (overrides the scenario's)");
  grf::cli::addCount(app, "--threads", threads, "Worker threads (the result does not depend on it)", 1, 1024);
  app.add_option("--out", options.out_dir, "Output directory");
  app.add_flag("--trajectory", options.trajectory, "Also write trajectory.csv");
  app.add_flag("--stop-at-groups", options.stop_at_groups, "Stop when the clusters equal the number of groups");
  grf::cli::addCount(app, "--metrics-stride", options.metrics_stride,
                     "Compute the metrics every N steps only, and at the last (large swarms; the first step at the "
                     "number of groups is then a multiple of N)",
                     1);
  app.add_option("--set", overrides, "Override one scenario key: --set model.sensing_range=0.3");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress line");
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;

  try {
    if (*seed_opt) overrides.push_back("seed=" + std::to_string(seed));
    if (*steps_opt) overrides.push_back("steps=" + std::to_string(steps));
    const grf::Scenario scenario = grf::loadScenario(scenario_path, overrides);
    options.threads = threads;
    options.stop = &grf::app::stopFlag();
    Progress progress(scenario.steps, !quiet);
    options.on_step = [&](const grf::SwarmMetrics& m, int min_clusters) { progress.update(m, min_clusters); };
    const grf::RunSummary s = grf::runSimulation(scenario, options);
    progress.finish();
    std::printf("%s\n", grf::summaryLine(s, true).c_str());
    if (!options.out_dir.empty()) std::printf("outputs in %s/\n", options.out_dir.c_str());
    // A stop signal that came after the last step ended nothing: the exit code says what the
    // summary line says.
    return s.interrupted ? grf::app::exitCode() : 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
