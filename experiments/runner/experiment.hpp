// An experiment: scenario configurations x methods x seeds, run in parallel, resumably, and
// aggregated into tables and curves (experiments.md). The file format:
//
//   name: fig3-segregation
//   runs: 100                  # seeds first_seed .. first_seed + runs - 1
//   first_seed: 1
//   stop_at_groups: true       # end a run when it reaches the number of groups
//   metrics_every: 50          # keep every Nth step of each run's metrics.csv
//   snapshot_steps: []         # steps at which each run also writes snapshot-<step>.svg
//   methods: [grf, gradient, global-potential]   # controllers, or variants of one:
//     # - {name: gradient-energy, controller: gradient, set: [gradient.energy=full]}
//   configurations:
//     - name: 5x10
//       scenario: ../deploy/scenarios/segregation-5x10.yaml   # relative to this file
//       set: [steps=20000]     # optional --set overrides
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "grf/scenario.hpp"

namespace grf::experiments {

struct Configuration {
  std::string name;
  std::string scenario_path;
  std::vector<std::string> overrides;
};

// A method: a controller, with optional --set overrides applied after the configuration's.
struct Method {
  std::string name;        // results go to OUT/<configuration>/<name>/
  std::string controller;  // grf | gradient | global-potential
  std::vector<std::string> overrides;
};

struct Experiment {
  std::string name;
  std::string source;
  std::uint32_t runs = 10;
  std::uint64_t first_seed = 1;
  bool stop_at_groups = false;
  std::uint64_t metrics_every = 1;
  std::vector<std::uint64_t> snapshot_steps;
  std::vector<Method> methods{{"grf", "grf", {}}};
  std::vector<Configuration> configurations;
};

// Parses and checks an experiment file; errors (ScenarioError) name the file, key and line.
// Every configuration's scenario is loaded once to check it.
Experiment loadExperiment(const std::string& path);

// One run of the batch.
struct RunSpec {
  std::string configuration;
  std::string method;
  std::uint64_t seed = 0;
  Scenario scenario;          // method and seed applied
  std::filesystem::path dir;  // OUT/<configuration>/<method>/seed-<seed>
  bool stop_at_groups = false;
  std::uint64_t metrics_every = 1;
  std::vector<std::uint64_t> snapshot_steps;
};

std::vector<RunSpec> planRuns(const Experiment& e, const std::filesystem::path& out);

// Whether a run's outputs are complete (summary.json written and not interrupted, metrics.csv there).
bool runFinished(const std::filesystem::path& dir);

struct BatchProgress {
  std::size_t done = 0, total = 0, skipped = 0;
  double elapsed_s = 0.0;
};

// Runs every unfinished run on `jobs` threads (one run per thread), each into a temporary
// folder renamed into place when complete, so an interruption leaves only whole runs.
// Returns the number of runs executed now.
std::size_t runBatch(const std::vector<RunSpec>& runs, unsigned jobs, const std::atomic<bool>* stop,
                     const std::function<void(const BatchProgress&)>& progress);

// Reads every finished run of `runs` (the plan) and writes OUT/aggregate.json (per configuration
// and method: runs, runs reaching the number of groups, min clusters mean and 99 % CI, steps to
// minimum median and 99 % CI, robot-steps; runs_planned and runs_missing) and
// OUT/<configuration>/<method>/curve.csv (per step: mean, 95 % and 99 % CI of clusters,
// cohesion and velocity error over runs; a run that stopped early keeps its last values).
// Both are functions of the runs' results only, so the same runs give the same bytes whichever
// hosts or shards ran them; the measured times are writeTiming's (timing.hpp). Returns the
// indices in `runs` of the planned runs not finished.
std::vector<std::size_t> aggregate(const Experiment& e, const std::vector<RunSpec>& runs,
                                   const std::filesystem::path& out);

}  // namespace grf::experiments
