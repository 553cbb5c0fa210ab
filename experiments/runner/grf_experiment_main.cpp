// grf-experiment: a batch of grf-sim runs (configurations x methods x seeds) in parallel,
// resumable, then aggregated. Command line here; the work in experiment.cpp / aggregate.cpp.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "experiment.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grf-experiment: run an experiment (configurations x methods x seeds) with grf-sim's core"};
  app.set_version_flag("--version", grf::versionLine("grf-experiment"));
  std::string path, out;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool aggregate_only = false, quiet = false;
  app.add_option("experiment", path, "Experiment YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "Output directory (default: runs/<experiment name>)");
  grf::cli::addCount(app, "--jobs", jobs, "Runs in parallel (one thread each)", 1, 256);
  app.add_flag("--aggregate-only", aggregate_only, "Only aggregate the runs already finished");
  app.add_flag("-q,--quiet", quiet, "No progress line");
  if (const auto rc = grf::cli::parse(app, argc, argv, "grf-experiment")) return *rc;
  try {
    const auto e = grf::experiments::loadExperiment(path);
    if (out.empty()) out = "runs/" + e.name;
    const auto runs = grf::experiments::planRuns(e, out);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t executed = 0;
    if (!aggregate_only) {
      const bool tty = !quiet && isatty(STDERR_FILENO);
      executed = grf::experiments::runBatch(runs, jobs, &g_stop, [&](const grf::experiments::BatchProgress& p) {
        if (!tty) return;
        const std::size_t now = p.done - p.skipped, left = p.total - p.done;
        const double eta = now > 0 ? p.elapsed_s / now * left : 0.0;
        const int width = 30, filled = static_cast<int>(width * p.done / std::max<std::size_t>(1, p.total));
        std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu runs  %.0f s elapsed  %.0f s left   ", filled,
                     "##############################", width - filled, "", p.done, p.total, p.elapsed_s, eta);
      });
      if (!quiet && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (executed > 0) grf::experiments::recordInvocation(out, wall, executed, jobs);
    grf::experiments::aggregate(e, runs, out, wall);
    std::printf("%s: %zu runs planned, %zu run now in %.1f s%s; results in %s/aggregate.json\n", e.name.c_str(),
                runs.size(), executed, wall, g_stop.load() ? " (interrupted: run again to resume)" : "", out.c_str());
    return g_stop.load() ? 130 : 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "grf-experiment: %s\n", ex.what());
    return 2;
  }
}
