// Aggregation of an experiment's finished runs into aggregate.json and per-method curves.
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiment.hpp"
#include "grf/run_output.hpp"
#include "statistics.hpp"

namespace grf::experiments {
namespace fs = std::filesystem;
namespace {

struct RunCurve {
  std::vector<std::uint64_t> steps;
  std::vector<double> clusters, cohesion, velocity_error;
};

RunCurve readCurve(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot open");
  RunCurve c;
  std::string line;
  std::getline(in, line);  // header: step,clusters,cohesion,velocity_error,collisions,...
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::stringstream ss(line);
    std::string f[4];
    for (auto& x : f)
      if (!std::getline(ss, x, ',')) throw std::runtime_error(csv.string() + ":" + std::to_string(row) + ": short row");
    c.steps.push_back(std::stoull(f[0]));
    c.clusters.push_back(std::stod(f[1]));
    c.cohesion.push_back(std::stod(f[2]));
    c.velocity_error.push_back(std::stod(f[3]));
  }
  return c;
}

// null when there is nothing to summarise (e.g. steps to the number of groups when no run got there).
nlohmann::json intervalJson(const Interval& i, const char* centre, bool empty) {
  if (empty) return nullptr;
  return {{centre, i.centre}, {"ci_low", i.low}, {"ci_high", i.high}};
}

// The scenario section holding the parameters of a controller (a switch over every one, so that
// a new controller cannot be forgotten here).
const char* parameterSection(Controller c) {
  switch (c) {
    case Controller::Grf: return "sampler";
    case Controller::Gradient: return "gradient";
    case Controller::GlobalPotential: return "global_potential";
    case Controller::Minimal: return "minimal";
    case Controller::PsoOrca: return "pso";
  }
  return "";
}

// The parameters of the scenario's controller (the method's: its controller= override is
// applied), as "key: value" strings in the scenario file's order.
nlohmann::json controllerParameters(const Scenario& s) {
  const std::string section = parameterSection(s.controller);
  std::istringstream yaml(scenarioToYaml(s));
  nlohmann::json out = nlohmann::json::array();
  bool inside = false;
  for (std::string line; std::getline(yaml, line);) {
    if (!line.empty() && line[0] != ' ') {
      inside = line == section + ":";
      continue;
    }
    const auto colon = line.find(':');
    if (inside && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ' && colon != std::string::npos) {
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      out.push_back(line.substr(2, colon - 2) + ": " + value);
    }
  }
  return out;
}

}  // namespace

std::vector<std::size_t> aggregate(const Experiment& e, const std::vector<RunSpec>& runs, const fs::path& out) {
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runFinished(runs[i].dir)) missing.push_back(i);
  nlohmann::json doc;
  doc["experiment"] = e.name;
  doc["runs_per_method"] = e.runs;
  doc["seeds"] = {e.first_seed, e.first_seed + e.runs - 1};
  doc["stop_at_groups"] = e.stop_at_groups;
  doc["runs_planned"] = runs.size();
  doc["runs_missing"] = missing.size();
  nlohmann::json configs = nlohmann::json::array();
  for (const Configuration& c : e.configurations) {
    nlohmann::json cj;
    cj["name"] = c.name;
    cj["scenario"] = c.scenario_path;
    cj["overrides"] = c.overrides;
    nlohmann::json methods = nlohmann::json::array();
    for (const Method& method : e.methods) {
      const std::string& m = method.name;
      std::vector<double> min_clusters, steps_to_min, steps_to_groups;
      std::vector<RunCurve> curves;
      double robot_steps = 0.0;
      std::uint32_t robots = 0, groups = 0, finished = 0, reached = 0;
      for (const RunSpec& r : runs) {
        if (r.configuration != c.name || r.method != m || !runFinished(r.dir)) continue;
        std::ifstream in(r.dir / "summary.json");
        const auto s = nlohmann::json::parse(in);
        ++finished;
        robots = s.at("robots");
        groups = s.at("groups");
        min_clusters.push_back(s.at("min_clusters").get<double>());
        steps_to_min.push_back(s.at("first_step_at_min").get<double>());
        if (!s.at("first_step_at_groups").is_null()) {
          ++reached;
          steps_to_groups.push_back(s.at("first_step_at_groups").get<double>());
        }
        robot_steps += s.at("steps").get<double>() * robots;
        curves.push_back(readCurve(r.dir / "metrics.csv"));
      }
      nlohmann::json mj;
      mj["method"] = m;
      mj["controller"] = method.controller;
      mj["method_overrides"] = method.overrides;
      for (const RunSpec& r : runs) {
        if (r.configuration == c.name && r.method == m) {
          mj["parameters"] = controllerParameters(r.scenario);
          break;
        }
      }
      mj["runs"] = finished;
      mj["robots"] = robots;
      mj["groups"] = groups;
      mj["reached_groups"] = reached;
      mj["min_clusters"] = intervalJson(meanInterval(min_clusters, 0.99), "mean", min_clusters.empty());
      mj["steps_to_min"] = intervalJson(medianInterval(steps_to_min, 0.99), "median", steps_to_min.empty());
      mj["steps_to_groups"] = intervalJson(medianInterval(steps_to_groups, 0.99), "median", steps_to_groups.empty());
      mj["robot_steps"] = robot_steps;
      methods.push_back(mj);

      // Curves over steps: the union of sampled steps; a run that ended keeps its last values.
      std::vector<std::uint64_t> steps;
      for (const RunCurve& rc : curves) steps.insert(steps.end(), rc.steps.begin(), rc.steps.end());
      std::sort(steps.begin(), steps.end());
      steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
      fs::create_directories(out / c.name / m);
      std::ofstream csv(out / c.name / m / "curve.csv");
      csv << "step,runs";
      for (const char* q : {"clusters", "cohesion", "velocity_error"})
        csv << ',' << q << "_mean," << q << "_ci95_low," << q << "_ci95_high," << q << "_ci99_low," << q
            << "_ci99_high";
      csv << '\n';
      std::vector<std::size_t> cursor(curves.size(), 0);
      for (std::uint64_t step : steps) {
        std::vector<double> values[3];
        for (std::size_t k = 0; k < curves.size(); ++k) {
          const RunCurve& rc = curves[k];
          while (cursor[k] + 1 < rc.steps.size() && rc.steps[cursor[k] + 1] <= step) ++cursor[k];
          values[0].push_back(rc.clusters[cursor[k]]);
          values[1].push_back(rc.cohesion[cursor[k]]);
          values[2].push_back(rc.velocity_error[cursor[k]]);
        }
        csv << step << ',' << curves.size();
        for (auto& v : values) {
          const Interval i95 = meanInterval(v, 0.95), i99 = meanInterval(v, 0.99);
          csv << ',' << formatDouble(i95.centre) << ',' << formatDouble(i95.low) << ',' << formatDouble(i95.high) << ','
              << formatDouble(i99.low) << ',' << formatDouble(i99.high);
        }
        csv << '\n';
      }
    }
    cj["methods"] = methods;
    configs.push_back(cj);
  }
  doc["configurations"] = configs;
  std::ofstream(out / "aggregate.json") << doc.dump(2) << '\n';
  return missing;
}

}  // namespace grf::experiments
