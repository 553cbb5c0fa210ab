// grf-experiment: a batch of grf-sim runs (configurations x methods x seeds) in parallel,
// resumable, then aggregated; or one shard of it (--shard K/N, experiments/CLUSTER.md), the
// shards merged afterwards by --aggregate-only. Command line here; the work in experiment.cpp,
// shard.cpp, aggregate.cpp and timing.cpp. The closing line goes to stdout; progress, warnings
// and errors to stderr.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "experiment.hpp"
#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "shard.hpp"
#include "timing.hpp"

namespace {

constexpr int kExitRunsMissing = 3;

// "a/b/seed-1, a/b/seed-2 and 5 more": the first missing runs, relative to OUT.
std::string missingList(const std::vector<grf::experiments::RunSpec>& runs, const std::vector<std::size_t>& missing,
                        const std::string& out) {
  constexpr std::size_t kShown = 5;
  std::string text;
  for (std::size_t k = 0; k < std::min(kShown, missing.size()); ++k) {
    if (k > 0) text += ", ";
    text += std::filesystem::path(runs[missing[k]].dir).lexically_relative(out).generic_string();
  }
  if (missing.size() > kShown) text += " and " + std::to_string(missing.size() - kShown) + " more";
  return text;
}

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-experiment";
  CLI::App app{"grf-experiment: run an experiment (configurations x methods x seeds) with grf-sim's core"};
  app.footer(
      "Exit code: 0 done, 2 bad arguments or experiment file, 3 --aggregate-only with planned runs missing\n"
      "(without --allow-missing), 130 or 143 stopped by SIGINT or SIGTERM (the finished runs are kept and\n"
      "aggregated: run again to resume).\n"
      "--shard K/N runs the plan's runs K, K+N, K+2N ... (counted from 1 in plan order) and does not aggregate;\n"
      "once every shard is done, --aggregate-only merges them (experiments/CLUSTER.md).");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string path, out, log_level;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool aggregate_only = false, allow_missing = false, quiet = false;
  std::string shard_text;
  app.add_option("experiment", path, "Experiment YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "Output directory (default: runs/<experiment name>)");
  grf::cli::addCount(app, "--jobs", jobs, "Runs in parallel (one thread each)", 1, 256);
  app.add_flag("--aggregate-only", aggregate_only,
               "Only aggregate the runs already finished (merges shards); exit 3 if planned runs are missing");
  app.add_flag("--allow-missing", allow_missing, "With --aggregate-only: exit 0 even if planned runs are missing");
  app.add_option("--shard", shard_text,
                 "Run only shard K of N (1 <= K <= N <= 10000) of the plan, and do not aggregate")
      ->check(CLI::Validator(
          [](std::string& text) {
            const auto parsed = grf::experiments::parseShard(text);
            if (!parsed.problem.empty())
              throw grf::cli::CountError("--shard: " + parsed.problem + ", got '" + text + "'");
            return std::string();
          },
          "K/N"));
  app.add_flag("-q,--quiet", quiet, "No progress line");
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  std::optional<grf::experiments::Shard> shard;
  if (!shard_text.empty()) shard = grf::experiments::parseShard(shard_text).value;
  if (shard && aggregate_only) {
    std::fprintf(stderr,
                 "%s: --shard with --aggregate-only: a shard does not aggregate (merge with --aggregate-only alone)\n",
                 kProgram);
    return 2;
  }
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    const auto e = grf::experiments::loadExperiment(path);
    if (out.empty()) out = "runs/" + e.name;
    const auto plan = grf::experiments::planRuns(e, out);
    const auto runs = shard ? grf::experiments::shardRuns(plan, *shard) : plan;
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
    if (executed > 0) grf::experiments::recordInvocation(out, wall, executed, jobs, shard);
    const bool stopped = grf::app::stopRequested();
    if (shard) {
      // The other shards' runs are missing here: aggregating now would aggregate a part.
      const std::size_t finished =
          static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](const grf::experiments::RunSpec& r) {
            return grf::experiments::runFinished(r.dir);
          }));
      std::printf(
          "%s: shard %s: %zu of the plan's %zu runs (runs %u, %u, %u ... in plan order), %zu run now in %.1f s, %zu "
          "of %zu finished%s; once all %u shards are done, merge with: grf-experiment %s --aggregate-only --out %s\n",
          e.name.c_str(), grf::experiments::shardName(*shard).c_str(), runs.size(), plan.size(), shard->index,
          shard->index + shard->count, shard->index + 2 * shard->count, executed, wall, finished, runs.size(),
          stopped ? " (interrupted: run again to resume)" : "", shard->count, path.c_str(), out.c_str());
      return grf::app::exitCode();
    }
    const auto missing = grf::experiments::aggregate(e, plan, out);
    grf::experiments::writeTiming(e, plan, out, wall);
    if (!missing.empty()) {
      spdlog::warn("{} of the {} planned runs missing (not finished): {}", missing.size(), plan.size(),
                   missingList(plan, missing, out));
    }
    const std::string missing_note = missing.empty() ? "" : fmt::format(", {} missing", missing.size());
    std::printf(
        "%s: %zu runs planned, %zu run now in %.1f s%s%s; results in %s/aggregate.json, times in %s/timing.json\n",
        e.name.c_str(), plan.size(), executed, wall, stopped ? " (interrupted: run again to resume)" : "",
        missing_note.c_str(), out.c_str(), out.c_str());
    if (aggregate_only && !missing.empty() && !allow_missing) return kExitRunsMissing;
    return grf::app::exitCode();
  } catch (const std::exception& ex) {
    spdlog::error("{}", ex.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
