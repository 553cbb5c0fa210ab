#include "experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "grf/sim_run.hpp"
#include "statistics.hpp"

namespace grf::experiments {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& n, const std::string& key, const std::string& what) {
  const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  throw ScenarioError(source + ":" + std::to_string(line) + ": " + key + ": " + what);
}

template <class T>
T scalar(const std::string& source, const YAML::Node& n, const std::string& key, const char* kind) {
  if (!n.IsScalar()) fail(source, n, key, std::string("expected ") + kind);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, n, key, std::string("expected ") + kind + ", got '" + n.Scalar() + "'");
  }
}

std::uint64_t positiveInteger(const std::string& source, const YAML::Node& n, const std::string& key) {
  const std::string text = n.IsScalar() ? n.Scalar() : "";
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    fail(source, n, key, "expected a positive integer, got '" + text + "'");
  const auto v = scalar<std::uint64_t>(source, n, key, "a positive integer");
  if (v == 0) fail(source, n, key, "must be >= 1");
  return v;
}

// The controllers, by their scenario-file names (the scenario's table).
bool isController(const std::string& name) {
  const auto names = controllerNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string controllerList() {
  std::string out;
  for (const auto& n : controllerNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Experiment loadExperiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": experiment file not found");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  Experiment e;
  e.source = path;
  if (!root.IsMap()) throw ScenarioError(path + ": expected a map of experiment keys");
  const fs::path base = fs::path(path).parent_path();
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "name") {
      e.name = scalar<std::string>(path, v, key, "a string");
    } else if (key == "description") {
      scalar<std::string>(path, v, key, "a string");
    } else if (key == "runs") {
      const auto runs = positiveInteger(path, v, key);
      if (runs > 100000) fail(path, v, key, "at most 100000 runs");
      e.runs = static_cast<std::uint32_t>(runs);
    } else if (key == "first_seed") {
      e.first_seed = positiveInteger(path, v, key);
    } else if (key == "stop_at_groups") {
      e.stop_at_groups = scalar<bool>(path, v, key, "true or false");
    } else if (key == "metrics_every") {
      e.metrics_every = positiveInteger(path, v, key);
    } else if (key == "snapshot_steps") {
      if (!v.IsSequence()) fail(path, v, key, "expected a list of steps");
      e.snapshot_steps.clear();
      for (const auto& s : v) {
        const std::string t = s.IsScalar() ? s.Scalar() : "";
        if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
          fail(path, s, key, "expected a step (integer >= 0), got '" + t + "'");
        e.snapshot_steps.push_back(s.as<std::uint64_t>());
      }
    } else if (key == "methods") {
      if (!v.IsSequence() || v.size() == 0) fail(path, v, key, "expected a non-empty list of methods");
      e.methods.clear();
      std::set<std::string> names;
      for (const auto& m : v) {
        Method method;
        if (m.IsMap()) {
          for (const auto& mkv : m) {
            const std::string mk = mkv.first.as<std::string>();
            const std::string full = key + "." + mk;
            if (mk == "name") {
              method.name = scalar<std::string>(path, mkv.second, full, "a string");
            } else if (mk == "controller") {
              method.controller = scalar<std::string>(path, mkv.second, full, "a controller name");
              if (!isController(method.controller))
                fail(path, mkv.second, full,
                     "unknown controller '" + method.controller + "' (" + controllerList() + ")");
            } else if (mk == "set") {
              if (!mkv.second.IsSequence()) fail(path, mkv.second, full, "expected a list of key=value");
              for (const auto& o : mkv.second) method.overrides.push_back(scalar<std::string>(path, o, full, "key=value"));
            } else {
              fail(path, mkv.first, full, "unknown key (known: name, controller, set)");
            }
          }
          if (method.name.empty()) fail(path, m, key + ".name", "missing");
          if (method.controller.empty()) fail(path, m, key + ".controller", "missing");
          if (method.name.find_first_of("/\\ ") != std::string::npos) fail(path, m, key + ".name", "no '/', '\\' or spaces");
        } else {
          method.name = method.controller = scalar<std::string>(path, m, key, "a method name");
          if (!isController(method.name))
            fail(path, m, key,
                 "unknown method '" + method.name + "' (" + controllerList() +
                     ", or a map with name, controller, set)");
        }
        if (!names.insert(method.name).second) fail(path, m, key, "duplicate method '" + method.name + "'");
        e.methods.push_back(method);
      }
    } else if (key == "configurations") {
      if (!v.IsSequence() || v.size() == 0) fail(path, v, key, "expected a non-empty list of configurations");
      std::set<std::string> names;
      for (const auto& c : v) {
        if (!c.IsMap()) fail(path, c, key, "expected a map with name, scenario and optional set");
        Configuration conf;
        for (const auto& ckv : c) {
          const std::string ck = ckv.first.as<std::string>();
          const std::string full = key + "." + ck;
          if (ck == "name") {
            conf.name = scalar<std::string>(path, ckv.second, full, "a string");
          } else if (ck == "scenario") {
            conf.scenario_path = (base / scalar<std::string>(path, ckv.second, full, "a path")).lexically_normal().string();
          } else if (ck == "set") {
            if (!ckv.second.IsSequence()) fail(path, ckv.second, full, "expected a list of key=value");
            for (const auto& o : ckv.second) conf.overrides.push_back(scalar<std::string>(path, o, full, "key=value"));
          } else {
            fail(path, ckv.first, full, "unknown key (known: name, scenario, set)");
          }
        }
        if (conf.name.empty()) fail(path, c, key + ".name", "missing");
        if (conf.scenario_path.empty()) fail(path, c, key + ".scenario", "missing");
        if (conf.name.find_first_of("/\\ ") != std::string::npos) fail(path, c, key + ".name", "no '/', '\\' or spaces");
        if (!names.insert(conf.name).second) fail(path, c, key + ".name", "duplicate configuration '" + conf.name + "'");
        e.configurations.push_back(conf);
      }
    } else {
      fail(path, kv.first, key,
           "unknown key (known: name, description, runs, first_seed, stop_at_groups, metrics_every, snapshot_steps, "
           "methods, configurations)");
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
        RunSpec spec{c.name, m.name, seed, loadScenario(c.scenario_path, overrides),
                     out / c.name / m.name / ("seed-" + std::to_string(seed)), e.stop_at_groups, e.metrics_every,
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
