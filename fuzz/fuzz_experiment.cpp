// fuzz_experiment: the experiment file parser of grf-experiment (experiments/runner:
// loadExperiment, then planRuns as the runner calls them), with the scenarios it loads.
//
// Input: the experiment YAML, optionally followed by a line "#%scenario" and a scenario YAML.
// The experiment is written to DIR/experiments/fuzz.yaml (DIR a fresh temporary folder); every
// configuration's scenario path that resolves inside DIR gets the input's scenario (or, without
// one, a small valid scenario) written there first, so the committed experiments/*.yaml (which
// name ../deploy/scenarios/X.yaml) work as seeds. A path outside DIR is left as it is, except
// that an input naming an existing file that is not a regular file, or a big one (/dev/zero, a
// FIFO: a read that never ends is the shell's business, not the parser's), is skipped.
//
// Expected: a ScenarioError (grf-experiment prints it and exits 2). A finding: any other
// exception, a crash, UB, a hang, or a broken invariant:
//   - every error names the experiment file, a scenario file or an override first;
//   - an experiment that loaded plans its runs without an error (loadExperiment checks every
//     configuration with every method: planning must not find what checking missed), one per
//     configuration x method x seed, with the seeds first_seed .. first_seed + runs - 1, each
//     into a folder of its own inside the output folder.
#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "experiment.hpp"
#include "fuzz_support.hpp"
#include "grf/scenario.hpp"
#include "grf/yaml_read.hpp"

namespace fs = std::filesystem;

namespace {

// The default scenario when the input has none: 2 groups of 2, a few steps.
const char* const kDefaultScenario =
    "name: fuzz\nsteps: 10\narena:\n  half_width: 1.0\ngroups:\n  count: 2\n  size: 2\n";

fs::path& workDir() {
  static fs::path dir;
  return dir;
}

fs::path experimentPath() { return workDir() / "experiments" / "fuzz.yaml"; }

void makeWorkDir() {
  const char* tmp = std::getenv("TMPDIR");
  fs::path base = tmp != nullptr && *tmp != '\0' ? fs::path(tmp) : fs::path("/tmp");
  std::error_code ec;
  if (fs::is_directory("/dev/shm", ec) && (tmp == nullptr || *tmp == '\0')) base = "/dev/shm";
  workDir() = base / ("grf-fuzz-experiment-" + std::to_string(getpid()));
  fs::remove_all(workDir(), ec);
}

bool isInside(const fs::path& p, const fs::path& dir) {
  const std::string s = p.string(), d = dir.string() + "/";
  return s.compare(0, d.size(), d) == 0;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// The configurations' scenario paths as loadExperiment resolves them (relative to the file's
// folder). Every pair of every map named "configurations" is looked at, duplicates included: a
// file the parser will not read is harmless.
std::vector<fs::path> scenarioPaths(const YAML::Node& root) {
  std::vector<fs::path> out;
  if (!root.IsMap()) return out;
  const fs::path base = experimentPath().parent_path();
  for (const auto& top : root) {
    if (!top.first.IsScalar() || top.first.Scalar() != "configurations" || !top.second.IsSequence()) continue;
    for (const auto& item : top.second) {
      if (!item.IsMap()) continue;
      for (const auto& kv : item) {
        if (kv.first.IsScalar() && kv.first.Scalar() == "scenario" && kv.second.IsScalar()) {
          out.push_back((base / kv.second.Scalar()).lexically_normal());
        }
      }
    }
  }
  return out;
}

// Lays out the files of one input; false when the input names a file it must not read.
bool prepare(const std::string& experiment, const std::string& scenario) {
  std::error_code ec;
  fs::remove_all(workDir(), ec);
  fs::create_directories(experimentPath().parent_path(), ec);
  if (ec) grf::fuzz::finding("cannot create %s: %s", workDir().c_str(), ec.message().c_str());
  writeFile(experimentPath(), experiment);
  YAML::Node doc;
  try {
    doc = grf::yaml::loadDocument(experiment, "fuzz", "experiment file");
  } catch (const grf::ScenarioError&) {
    return true;  // loadExperiment fails on it before reading any scenario
  }
  for (const fs::path& p : scenarioPaths(doc)) {
    if (isInside(p, workDir())) {
      if (p == experimentPath() || fs::exists(p, ec)) continue;
      fs::create_directories(p.parent_path(), ec);
      if (!ec) writeFile(p, scenario);
      continue;
    }
    if (!fs::exists(p, ec) || fs::is_directory(p, ec)) continue;
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) > (1u << 20)) return false;
  }
  return true;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

void checkError(const grf::ScenarioError& e) {
  const std::string what = e.what();
  // The experiment file, a scenario file it names (anywhere), or an override of one.
  if (!startsWith(what, experimentPath().string()) && !startsWith(what, "--set ") && !startsWith(what, "/") &&
      !startsWith(what, workDir().string())) {
    grf::fuzz::finding("a ScenarioError that names no file and no override: %s", what.c_str());
  }
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  makeWorkDir();
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(workDir(), ec);
  });
  return 0;
}

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool has_scenario = false;
  auto [experiment, scenario] = grf::fuzz::splitAtLine(grf::fuzz::asText(data, size), "#%scenario", &has_scenario);
  if (!has_scenario) scenario = kDefaultScenario;
  if (!prepare(experiment, scenario)) return -1;

  grf::experiments::Experiment e;
  try {
    e = grf::experiments::loadExperiment(experimentPath().string());
  } catch (const grf::ScenarioError& err) {
    checkError(err);
    grf::fuzz::note("error: %s", err.what());
    return 0;
  }

  if (e.runs == 0 || e.methods.empty() || e.configurations.empty()) {
    grf::fuzz::finding("an experiment without runs, methods or configurations was accepted");
  }
  if (e.first_seed > std::numeric_limits<std::uint64_t>::max() - (e.runs - 1)) {
    grf::fuzz::finding("first_seed %llu with %u runs was accepted: the seeds wrap around past 2^64 - 1",
                       static_cast<unsigned long long>(e.first_seed), e.runs);
  }
  const std::uint64_t planned = static_cast<std::uint64_t>(e.runs) * e.methods.size() * e.configurations.size();
  grf::fuzz::note("accepted: %s, %llu runs", e.name.c_str(), static_cast<unsigned long long>(planned));
  if (planned > 64) return 0;  // planning loads one scenario per run: only small batches
  const fs::path out = workDir() / "out";
  std::vector<grf::experiments::RunSpec> runs;
  try {
    runs = grf::experiments::planRuns(e, out);
  } catch (const grf::ScenarioError& err) {
    grf::fuzz::finding("an experiment that loaded fails to plan: %s", err.what());
  }
  if (runs.size() != planned) {
    grf::fuzz::finding("%zu runs planned, %llu expected", runs.size(), static_cast<unsigned long long>(planned));
  }
  std::set<std::string> dirs;
  for (const auto& r : runs) {
    if (r.seed < e.first_seed || r.seed - e.first_seed >= e.runs || r.scenario.seed != r.seed) {
      grf::fuzz::finding("run %s/%s has seed %llu (scenario seed %llu)", r.configuration.c_str(), r.method.c_str(),
                         static_cast<unsigned long long>(r.seed), static_cast<unsigned long long>(r.scenario.seed));
    }
    // Each run has a folder of its own, inside OUT (the names become folder names).
    const fs::path dir = r.dir.lexically_normal();
    if (!isInside(dir, out)) grf::fuzz::finding("run folder %s lies outside %s", r.dir.c_str(), out.c_str());
    if (!dirs.insert(dir.string()).second) grf::fuzz::finding("two runs write to %s", dir.c_str());
  }
  return 0;
}
