// grf-sim: a whole GRF run in one process, no DDS. Command line parsed here; the run itself
// is grf::runSimulation.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "grf/cli_counts.hpp"
#include "grf/run_recorder.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

// A one-line progress report on a terminal, at most four times a second.
class Progress {
 public:
  Progress(std::uint64_t total, bool enabled) : total_(total), enabled_(enabled), start_(Clock::now()), last_(start_) {}
  void update(const grf::SwarmMetrics& m, int min_clusters) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250) && m.step != total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(m.step) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - m.step) / rate : 0.0;
    std::fprintf(stderr, "\rstep %llu/%llu  clusters %d (min %d)  cohesion %.3f  %.0f steps/s  %.1f s left   ",
                 static_cast<unsigned long long>(m.step), static_cast<unsigned long long>(total_), m.clusters,
                 min_clusters, m.cohesion, rate, left);
  }
  void finish() {
    if (enabled_) std::fputc('\n', stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  bool enabled_;
  Clock::time_point start_, last_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grf-sim: run a GRF swarm scenario in one process (no DDS)"};
  app.set_version_flag("--version", grf::versionLine("grf-sim"));
  std::string scenario_path;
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
  app.add_option("--set", overrides, "Override one scenario key: --set model.sensing_range=0.3");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress line");
  if (const auto rc = grf::cli::parse(app, argc, argv, "grf-sim")) return *rc;

  try {
    if (*seed_opt) overrides.push_back("seed=" + std::to_string(seed));
    if (*steps_opt) overrides.push_back("steps=" + std::to_string(steps));
    const grf::Scenario scenario = grf::loadScenario(scenario_path, overrides);
    options.threads = threads;
    options.stop = &g_stop;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    Progress progress(scenario.steps, !quiet && isatty(STDERR_FILENO));
    options.on_step = [&](const grf::SwarmMetrics& m, int min_clusters) { progress.update(m, min_clusters); };
    const grf::RunSummary s = grf::runSimulation(scenario, options);
    progress.finish();
    std::printf("%s\n", grf::summaryLine(s, true).c_str());
    if (!options.out_dir.empty()) std::printf("outputs in %s/\n", options.out_dir.c_str());
    return s.interrupted ? 130 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grf-sim: %s\n", e.what());
    return 2;
  }
}
