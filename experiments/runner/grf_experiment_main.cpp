// grf-experiment: a batch of grf-sim runs (configurations x methods x seeds) in parallel,
// resumable, then aggregated. Command line here; the work in experiment.cpp / aggregate.cpp.
// The closing line goes to stdout; progress and errors to stderr.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "experiment.hpp"
#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"

namespace {

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-experiment";
  CLI::App app{"grf-experiment: run an experiment (configurations x methods x seeds) with grf-sim's core"};
  app.footer(
      "Exit code: 0 done, 2 bad arguments or experiment file, 130 or 143 stopped by SIGINT or SIGTERM\n"
      "(the finished runs are kept and aggregated: run again to resume).");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string path, out, log_level;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool aggregate_only = false, quiet = false;
  app.add_option("experiment", path, "Experiment YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "Output directory (default: runs/<experiment name>)");
  grf::cli::addCount(app, "--jobs", jobs, "Runs in parallel (one thread each)", 1, 256);
  app.add_flag("--aggregate-only", aggregate_only, "Only aggregate the runs already finished");
  app.add_flag("-q,--quiet", quiet, "No progress line");
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    const auto e = grf::experiments::loadExperiment(path);
    if (out.empty()) out = "runs/" + e.name;
    const auto runs = grf::experiments::planRuns(e, out);
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t executed = 0;
    if (!aggregate_only) {
      grf::app::StatusLine line(!quiet);
      const auto progress = [&](const grf::experiments::BatchProgress& p) {
        if (!line.due() && p.done != p.total) return;
        const std::size_t now = p.done - p.skipped, left = p.total - p.done;
        const double eta = now > 0 ? p.elapsed_s / static_cast<double>(now) * static_cast<double>(left) : 0.0;
        const std::size_t width = 30, filled = width * p.done / std::max<std::size_t>(1, p.total);
        line.show(fmt::format("[{}{}] {}/{} runs  {:.0f} s elapsed  {:.0f} s left", std::string(filled, '#'),
                              std::string(width - filled, ' '), p.done, p.total, p.elapsed_s, eta));
      };
      executed = grf::experiments::runBatch(runs, jobs, &grf::app::stopFlag(), progress);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (executed > 0) grf::experiments::recordInvocation(out, wall, executed, jobs);
    grf::experiments::aggregate(e, runs, out, wall);
    const bool stopped = grf::app::stopRequested();
    std::printf("%s: %zu runs planned, %zu run now in %.1f s%s; results in %s/aggregate.json\n", e.name.c_str(),
                runs.size(), executed, wall, stopped ? " (interrupted: run again to resume)" : "", out.c_str());
    return grf::app::exitCode();
  } catch (const std::exception& ex) {
    spdlog::error("{}", ex.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
