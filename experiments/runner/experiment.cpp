#include "experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "grf/sim_run.hpp"
#include "grf/yaml_read.hpp"
#include "statistics.hpp"

namespace grf::experiments {
namespace fs = std::filesystem;
namespace {

// Decimal digits only (no sign), at least 1.
std::uint64_t positiveInteger(const yaml::Value& v) {
  const auto n = v.node().IsScalar() ? yaml::parseDigits(v.node().Scalar()) : std::nullopt;
  if (!n) v.error("expected a positive integer, got " + yaml::describe(v.node()));
  if (*n == 0) v.error("must be >= 1");
  return *n;
}

// One item of a list; its errors name the list's key ("methods: ...") at the item's line.
yaml::Value itemOf(const yaml::Value& list, const YAML::Node& item) {
  return yaml::Value(list.source(), item, list.key(), item.Mark());
}

// A list of --set overrides ("key=value" strings).
std::vector<std::string> overrideList(const yaml::Value& v) {
  if (!v.node().IsSequence()) v.error("expected a list of key=value");
  std::vector<std::string> out;
  for (const auto& o : v.node()) out.push_back(itemOf(v, o).string("key=value"));
  return out;
}

// A method or configuration name becomes a folder name.
void checkFolderName(const yaml::Value& item, const std::string& name) {
  if (name.find_first_of("/\\ ") != std::string::npos) {
    yaml::fail(item.source(), item.key() + ".name", item.mark(), "no '/', '\\' or spaces");
  }
}

// The controllers, by their scenario-file names (the scenario's table).
bool isController(const std::string& name) {
  const auto names = controllerNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string controllerList() { return yaml::joinNames(controllerNames()); }

Method readMethod(const yaml::Value& m) {
  Method method;
  if (!m.node().IsMap()) {
    method.name = method.controller = m.string("a method name");
    if (!isController(method.name)) {
      m.error("unknown method '" + method.name + "' (" + controllerList() + ", or a map with name, controller, set)");
    }
    return method;
  }
  const yaml::Section sec(m.source(), m.node(), m.key(), m.mark(), {"name", "controller", "set"});
  if (auto v = sec.get("name")) method.name = v->string();
  if (auto v = sec.get("controller")) {
    method.controller = v->string("a controller name");
    if (!isController(method.controller)) {
      v->error("unknown controller '" + method.controller + "' (" + controllerList() + ")");
    }
  }
  if (auto v = sec.get("set")) method.overrides = overrideList(*v);
  if (method.name.empty()) yaml::fail(m.source(), m.key() + ".name", m.mark(), "missing");
  if (method.controller.empty()) {
    yaml::fail(m.source(), m.key() + ".controller", m.mark(), "missing");
  }
  checkFolderName(m, method.name);
  return method;
}

Configuration readConfiguration(const yaml::Value& c, const fs::path& base) {
  if (!c.node().IsMap()) c.error("expected a map with name, scenario and optional set");
  const yaml::Section sec(c.source(), c.node(), c.key(), c.mark(), {"name", "scenario", "set"});
  Configuration conf;
  if (auto v = sec.get("name")) conf.name = v->string();
  if (auto v = sec.get("scenario")) {
    conf.scenario_path = (base / v->string("a path")).lexically_normal().string();
  }
  if (auto v = sec.get("set")) conf.overrides = overrideList(*v);
  if (conf.name.empty()) yaml::fail(c.source(), c.key() + ".name", c.mark(), "missing");
  if (conf.scenario_path.empty()) {
    yaml::fail(c.source(), c.key() + ".scenario", c.mark(), "missing");
  }
  checkFolderName(c, conf.name);
  return conf;
}

}  // namespace

Experiment loadExperiment(const std::string& path) {
  const std::string kind = "experiment file";
  const yaml::Source src{path, {}};
  const YAML::Node root = yaml::loadDocument(yaml::readTextFile(path, kind), path, kind);
  if (!root.IsMap()) throw ScenarioError(path + ": expected a map of experiment keys");
  const yaml::Section top(src, root, "", root.Mark(),
                          {"name", "description", "runs", "first_seed", "stop_at_groups", "metrics_every",
                           "snapshot_steps", "methods", "configurations"});
  Experiment e;
  e.source = path;
  if (auto v = top.get("name")) e.name = v->string();
  if (auto v = top.get("description")) v->string();
  if (auto v = top.get("runs")) {
    const auto runs = positiveInteger(*v);
    if (runs > 100000) v->error("at most 100000 runs");
    e.runs = static_cast<std::uint32_t>(runs);
  }
  if (auto v = top.get("first_seed")) e.first_seed = positiveInteger(*v);
  if (auto v = top.get("stop_at_groups")) e.stop_at_groups = v->boolean();
  if (auto v = top.get("metrics_every")) e.metrics_every = positiveInteger(*v);
  if (auto v = top.get("snapshot_steps")) {
    if (!v->node().IsSequence()) v->error("expected a list of steps");
    for (const auto& s : v->node()) {
      const auto step = s.IsScalar() ? yaml::parseDigits(s.Scalar()) : std::nullopt;
      if (!step) itemOf(*v, s).error("expected a step (integer >= 0), got " + yaml::describe(s));
      e.snapshot_steps.push_back(*step);
    }
  }
  if (auto v = top.get("methods")) {
    if (!v->node().IsSequence() || v->node().size() == 0) {
      v->error("expected a non-empty list of methods");
    }
    e.methods.clear();
    std::set<std::string> names;
    for (const auto& m : v->node()) {
      const Method method = readMethod(itemOf(*v, m));
      if (!names.insert(method.name).second) {
        itemOf(*v, m).error("duplicate method '" + method.name + "'");
      }
      e.methods.push_back(method);
    }
  }
  if (auto v = top.get("configurations")) {
    if (!v->node().IsSequence() || v->node().size() == 0) {
      v->error("expected a non-empty list of configurations");
    }
    const fs::path base = fs::path(path).parent_path();
    std::set<std::string> names;
    for (const auto& c : v->node()) {
      const Configuration conf = readConfiguration(itemOf(*v, c), base);
      if (!names.insert(conf.name).second) {
        yaml::fail(src, v->key() + ".name", c.Mark(), "duplicate configuration '" + conf.name + "'");
      }
      e.configurations.push_back(conf);
    }
  }
  if (e.name.empty()) throw ScenarioError(path + ": name: missing");
  if (e.configurations.empty()) throw ScenarioError(path + ": configurations: missing");
  // Every configuration with every method's overrides: fails early, with the scenario's own message.
  for (const Configuration& conf : e.configurations) {
    for (const Method& m : e.methods) {
      std::vector<std::string> overrides = conf.overrides;
      overrides.insert(overrides.end(), m.overrides.begin(), m.overrides.end());
      loadScenario(conf.scenario_path, overrides);
    }
  }
  return e;
}

std::vector<RunSpec> planRuns(const Experiment& e, const fs::path& out) {
  std::vector<RunSpec> runs;
  for (const Configuration& c : e.configurations) {
    for (const Method& m : e.methods) {
      for (std::uint32_t r = 0; r < e.runs; ++r) {
        const std::uint64_t seed = e.first_seed + r;
        std::vector<std::string> overrides = c.overrides;
        overrides.push_back("controller=" + m.controller);
        overrides.insert(overrides.end(), m.overrides.begin(), m.overrides.end());
        overrides.push_back("seed=" + std::to_string(seed));
        RunSpec spec{c.name,
                     m.name,
                     seed,
                     loadScenario(c.scenario_path, overrides),
                     out / c.name / m.name / ("seed-" + std::to_string(seed)),
                     e.stop_at_groups,
                     e.metrics_every,
                     e.snapshot_steps};
        runs.push_back(std::move(spec));
      }
    }
  }
  return runs;
}

bool runFinished(const fs::path& dir) {
  // metrics.csv too: the committed results keep only summaries, and curves need the metrics.
  if (!fs::exists(dir / "metrics.csv")) return false;
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return !j.at("interrupted").get<bool>();
  } catch (const std::exception&) {
    return false;
  }
}

std::size_t runBatch(const std::vector<RunSpec>& runs, unsigned jobs, const std::atomic<bool>* stop,
                     const std::function<void(const BatchProgress&)>& progress) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runFinished(runs[i].dir)) todo.push_back(i);
  BatchProgress p;
  p.total = runs.size();
  p.skipped = runs.size() - todo.size();
  p.done = p.skipped;
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::size_t executed = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      if (stop != nullptr && stop->load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const RunSpec& r = runs[todo[k]];
      try {
        const fs::path partial = r.dir.string() + ".partial";
        fs::remove_all(partial);
        SimRunOptions o;
        o.threads = 1;  // parallelism is across runs
        o.out_dir = partial.string();
        o.stop_at_groups = r.stop_at_groups;
        o.metrics_every = r.metrics_every;
        o.snapshot_steps = r.snapshot_steps;
        o.final_snapshot = false;  // thousands of runs: only the snapshots asked for
        o.stop = stop;
        const RunSummary s = runSimulation(r.scenario, o);
        if (s.interrupted) {
          fs::remove_all(partial);
          return;
        }
        fs::remove_all(r.dir);
        fs::rename(partial, r.dir);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++executed;
      ++p.done;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) progress(p);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::max(1u, jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return executed;
}

}  // namespace grf::experiments
