// The experiment runner: file errors, one initial state per seed for every method, resuming
// without redoing finished runs, interruption, aggregation on known inputs, the shards' slices
// and the measured times kept apart from the results.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "experiment.hpp"
#include "grf/world.hpp"
#include "shard.hpp"
#include "timing.hpp"

namespace grf::experiments {
namespace {
namespace fs = std::filesystem;

class ExperimentTest : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) /
          ("grf_experiment_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "small.yaml")
        << "name: small\nsteps: 60\narena: {half_width: 1.0}\ngroups: {count: 2, size: 3}\n";
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  Experiment tiny(std::uint32_t runs = 2) {
    return loadExperiment(write("e.yaml", "name: tiny\nruns: " + std::to_string(runs) +
                                              "\nmethods: [grf, gradient]\nconfigurations:\n"
                                              "  - name: small\n    scenario: small.yaml\n"));
  }
};

TEST_F(ExperimentTest, ErrorsNameFileKeyAndLine) {
  const auto p = write("bad.yaml", "name: x\nruns: 0\nconfigurations: []\n");
  try {
    loadExperiment(p.string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ":2: runs: must be >= 1");
  }
  const auto q =
      write("bad2.yaml", "name: x\nmethods: [grf, magic]\nconfigurations:\n  - {name: a, scenario: small.yaml}\n");
  EXPECT_THROW(loadExperiment(q.string()), ScenarioError);
  const auto r =
      write("bad3.yaml", "name: x\nconfigurations:\n  - {name: a, scenario: small.yaml, set: [model.dt=-1]}\n");
  try {
    loadExperiment(r.string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("model.dt"), std::string::npos) << e.what();
  }
}

TEST_F(ExperimentTest, MethodVariantsOfOneController) {
  const auto e = loadExperiment(write("v.yaml",
                                      "name: v\nruns: 1\nmethods:\n  - gradient\n"
                                      "  - {name: gradient-energy, controller: gradient, set: [gradient.energy=full]}\n"
                                      "configurations:\n  - {name: small, scenario: small.yaml}\n"));
  ASSERT_EQ(e.methods.size(), 2u);
  const auto runs = planRuns(e, dir / "out");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].method, "gradient");
  EXPECT_EQ(runs[0].scenario.gradient.energy, GradientEnergy::Potential);
  EXPECT_EQ(runs[1].method, "gradient-energy");
  EXPECT_EQ(runs[1].scenario.controller, Controller::Gradient);
  EXPECT_EQ(runs[1].scenario.gradient.energy, GradientEnergy::Full);
  EXPECT_EQ(runs[1].dir, dir / "out" / "small" / "gradient-energy" / "seed-1");
  for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
           {"  - {name: a, controller: magic}\n", ":5: methods.controller: unknown controller 'magic'"},
           {"  - {controller: grf}\n", ":5: methods.name: missing"},
           {"  - {name: a, controller: grf, colour: red}\n", ":5: methods.colour: unknown key"},
           {"  - grf\n  - {name: grf, controller: gradient}\n", ":6: methods: duplicate method 'grf'"},
           {"  - {name: a, controller: grf, set: [gradient.energy=sideways]}\n", "gradient.energy"}}) {
    const auto p =
        write("bad-method.yaml", "name: x\nconfigurations:\n  - {name: a, scenario: small.yaml}\nmethods:\n" + text);
    try {
      loadExperiment(p.string());
      ADD_FAILURE() << "no error for " << text;
    } catch (const ScenarioError& err) {
      EXPECT_NE(std::string(err.what()).find(where), std::string::npos) << err.what();
    }
  }
}

// Read with the scenario's YAML helpers: what yaml-cpp used to throw or quietly accept is an
// error naming file, key and line.
TEST_F(ExperimentTest, MalformedFilesNameFileKeyAndLine) {
  const std::string conf = "configurations:\n  - {name: a, scenario: small.yaml}\n";
  for (const auto& [text, what] : std::vector<std::pair<std::string, std::string>>{
           {"name: x\nname: y\n" + conf, ":2: name: duplicate key"},
           {"name: x\n? [a]\n: 1\n" + conf, ":2: keys must be plain names, got a list"},
           {"name: x\nmethods:\n  - {? [a] : 1}\n" + conf, ":3: methods: keys must be plain names"},
           {"name: x\nsnapshot_steps: [0, 99999999999999999999999]\n" + conf,
            ":2: snapshot_steps: expected a step (integer >= 0), got '99999999999999999999999'"},
           {"name: x\nruns: [1]\n" + conf, ":2: runs: expected a positive integer, got a list"},
           {"name: x\nstop_at_groups: maybe\n" + conf, ":2: stop_at_groups: expected true or false, got 'maybe'"},
           {"name: x\n" + conf + "---\nname: y\n", ":5: an experiment file holds one YAML document"}}) {
    const auto p = write("malformed.yaml", text);
    try {
      loadExperiment(p.string());
      ADD_FAILURE() << "no error for " << text;
    } catch (const ScenarioError& err) {
      EXPECT_EQ(std::string(err.what()).rfind(p.string() + what, 0), 0u) << err.what();
    }
  }
  try {
    loadExperiment(dir.string());
    ADD_FAILURE() << "no error for a directory";
  } catch (const ScenarioError& err) {
    EXPECT_EQ(std::string(err.what()), dir.string() + ": is a directory, not an experiment file");
  }
  const auto ok = write("ok.yaml", "name: x\nstop_at_groups: yes\n" + conf);
  EXPECT_TRUE(loadExperiment(ok.string()).stop_at_groups);
}

TEST_F(ExperimentTest, EveryMethodStartsFromTheSameStatePerSeed) {
  const auto runs = planRuns(tiny(), dir / "out");
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].method, "grf");
  EXPECT_EQ(runs[2].method, "gradient");
  EXPECT_EQ(runs[0].seed, runs[2].seed);
  const SwarmState a = initialState(runs[0].scenario), b = initialState(runs[2].scenario);
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].position.x, b.robots[i].position.x);
    EXPECT_EQ(a.robots[i].velocity.y, b.robots[i].velocity.y);
  }
  EXPECT_NE(initialState(runs[0].scenario).robots[0].position.x, initialState(runs[1].scenario).robots[0].position.x);
}

TEST_F(ExperimentTest, ResumesWithoutRedoingFinishedRuns) {
  const auto runs = planRuns(tiny(), dir / "out");
  EXPECT_EQ(runBatch(runs, 2, nullptr, {}), 4u);
  for (const auto& r : runs) EXPECT_TRUE(runFinished(r.dir));
  const auto stamp = fs::last_write_time(runs[1].dir / "summary.json");
  EXPECT_EQ(runBatch(runs, 2, nullptr, {}), 0u);  // nothing left to do
  fs::remove_all(runs[3].dir);                    // as if it had been interrupted
  fs::create_directories(runs[3].dir.string() + ".partial");
  std::size_t reported = 0;
  EXPECT_EQ(runBatch(runs, 2, nullptr, [&](const BatchProgress& p) { reported = p.done; }), 1u);
  EXPECT_EQ(reported, 4u);
  EXPECT_TRUE(runFinished(runs[3].dir));
  EXPECT_FALSE(fs::exists(runs[3].dir.string() + ".partial"));
  EXPECT_EQ(fs::last_write_time(runs[1].dir / "summary.json"), stamp);
}

TEST_F(ExperimentTest, StoppedBatchKeepsNoPartialRun) {
  const auto runs = planRuns(tiny(), dir / "out");
  std::atomic<bool> stop{true};
  EXPECT_EQ(runBatch(runs, 2, &stop, {}), 0u);
  for (const auto& r : runs) EXPECT_FALSE(runFinished(r.dir));
}

// Hand-written run outputs, so the aggregate can be checked exactly.
void fakeRun(const RunSpec& r, int min_clusters, std::uint64_t at_min, bool reached, const std::string& metrics) {
  fs::create_directories(r.dir);
  nlohmann::json s{{"robots", 6},   {"groups", 2},  {"min_clusters", min_clusters}, {"first_step_at_min", at_min},
                   {"wall_s", 0.5}, {"steps", 100}, {"interrupted", false}};
  s["first_step_at_groups"] = reached ? nlohmann::json(at_min) : nlohmann::json(nullptr);
  std::ofstream(r.dir / "summary.json") << s.dump();
  std::ofstream(r.dir / "metrics.csv") << "step,clusters,cohesion,velocity_error,collisions\n" << metrics;
}

TEST_F(ExperimentTest, AggregatesKnownInputs) {
  const Experiment e = tiny(2);
  const auto runs = planRuns(e, dir / "out");
  fakeRun(runs[0], 2, 40, true, "0,6,1.0,0.5,0\n50,2,0.5,0.1,0\n");                    // grf seed 1: stopped at 50
  fakeRun(runs[1], 3, 80, false, "0,6,1.0,0.5,0\n50,4,0.7,0.3,0\n100,3,0.6,0.2,0\n");  // grf seed 2
  fakeRun(runs[2], 5, 10, false, "0,6,1.0,0.5,0\n100,5,0.9,0.4,0\n");                  // gradient seed 1
  // gradient seed 2 missing: not finished, left out
  EXPECT_EQ(aggregate(e, runs, dir / "out"), std::vector<std::size_t>{3});
  std::ifstream in(dir / "out" / "aggregate.json");
  const auto a = nlohmann::json::parse(in);
  EXPECT_EQ(a["runs_planned"], 4);
  EXPECT_EQ(a["runs_missing"], 1);
  // Results only: the measured times (which differ between any two batches) are timing.json's.
  for (const char* measured : {"batch_wall_s", "invocations"}) EXPECT_FALSE(a.contains(measured)) << measured;
  const auto& grf = a["configurations"][0]["methods"][0];
  EXPECT_EQ(grf["method"], "grf");
  EXPECT_EQ(grf["runs"], 2);
  EXPECT_EQ(grf["reached_groups"], 1);
  EXPECT_DOUBLE_EQ(grf["min_clusters"]["mean"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(grf["steps_to_min"]["median"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(grf["steps_to_groups"]["median"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(grf["robot_steps"].get<double>(), 1200.0);
  for (const char* measured : {"run_wall_s_sum", "us_per_robot_step"}) EXPECT_FALSE(grf.contains(measured)) << measured;
  const auto& grad = a["configurations"][0]["methods"][1];
  EXPECT_EQ(grad["runs"], 1);
  EXPECT_TRUE(grad["steps_to_groups"].is_null());

  // Curve: step 100 averages seed 2's value (3) with seed 1's last value (2).
  std::ifstream curve(dir / "out" / "small" / "grf" / "curve.csv");
  std::string header, row0, row50, row100;
  std::getline(curve, header);
  std::getline(curve, row0);
  std::getline(curve, row50);
  std::getline(curve, row100);
  EXPECT_EQ(row0.substr(0, 8), "0,2,6,6,");
  EXPECT_EQ(row50.substr(0, 7), "50,2,3,");
  EXPECT_EQ(row100.substr(0, 10), "100,2,2.5,");
}

nlohmann::json readTiming(const fs::path& out) {
  std::ifstream in(out / "timing.json");
  return nlohmann::json::parse(in);
}

TEST_F(ExperimentTest, WallTimeAddsUpOverResumedInvocations) {
  const Experiment e = tiny(1);
  const auto runs = planRuns(e, dir / "out");
  fakeRun(runs[0], 2, 40, true, "0,6,1.0,0.5,0\n");
  fakeRun(runs[1], 3, 80, false, "0,6,1.0,0.5,0\n");
  recordInvocation(dir / "out", 100.0, 1, 2);  // a first session, interrupted
  recordInvocation(dir / "out", 25.5, 1, 2);   // the rest, resumed
  writeTiming(e, runs, dir / "out", 3.0);      // 3.0: this call's own time, superseded by the log
  const auto t = readTiming(dir / "out");
  EXPECT_DOUBLE_EQ(t["batch_wall_s"].get<double>(), 125.5);
  EXPECT_EQ(t["invocation_count"], 2);
  ASSERT_EQ(t["invocations"].size(), 2u);
  EXPECT_EQ(t["invocations"][1]["runs_executed"], 1);
  EXPECT_EQ(t["invocations"][1]["file"], "batches.json");
  EXPECT_TRUE(t["invocations"][1]["shard"].is_null());
  EXPECT_EQ(t["hosts"].size(), 1u);
  // Per method: the runs' own wall_s (0.5 each in fakeRun) over their robot-steps (6 x 100).
  const auto& grf = t["configurations"][0]["methods"][0];
  EXPECT_EQ(grf["method"], "grf");
  EXPECT_DOUBLE_EQ(grf["run_wall_s_sum"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(grf["robot_steps_per_s"].get<double>(), 1200.0);
  EXPECT_DOUBLE_EQ(grf["us_per_robot_step"].get<double>(), 0.5e6 / 600.0);
  std::ofstream(dir / "out" / "batches.json") << "[1, 2]";
  EXPECT_THROW(writeTiming(e, runs, dir / "out", 3.0), std::runtime_error);
}

TEST_F(ExperimentTest, NoInvocationRecordedGivesThisCallsTime) {
  const Experiment e = tiny(1);
  writeTiming(e, planRuns(e, dir / "out"), dir / "out", 3.0);
  const auto t = readTiming(dir / "out");
  EXPECT_DOUBLE_EQ(t["batch_wall_s"].get<double>(), 3.0);
  EXPECT_EQ(t["invocation_count"], 0);
  EXPECT_EQ(t["configurations"][0]["methods"][1]["runs"], 0);
}

// Shards write a file each (hosts sharing OUT never write the same file); the batch's time adds
// up every one of them and batches.json's.
TEST_F(ExperimentTest, ShardInvocationsHaveFilesOfTheirOwn) {
  const Experiment e = tiny(1);
  const auto runs = planRuns(e, dir / "out");
  recordInvocation(dir / "out", 10.0, 2, 1);
  recordInvocation(dir / "out", 1.0, 1, 4, Shard{1, 3});
  recordInvocation(dir / "out", 2.0, 1, 4, Shard{2, 3});
  recordInvocation(dir / "out", 4.0, 1, 4, Shard{2, 3});  // shard 2 resumed by the same process
  std::vector<std::string> files;
  for (const auto& f : fs::directory_iterator(dir / "out" / "batches")) files.push_back(f.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 3u);  // no .tmp left
  EXPECT_EQ(files[0].rfind("shard-1-of-3-", 0), 0u) << files[0];
  EXPECT_EQ(files[1].rfind("shard-2-of-3-", 0), 0u) << files[1];
  EXPECT_NE(files[1], files[2]);
  std::ifstream log(dir / "out" / "batches.json");
  EXPECT_EQ(nlohmann::json::parse(log)["invocations"].size(), 1u);  // the shards left it alone
  writeTiming(e, runs, dir / "out", 0.0);
  const auto t = readTiming(dir / "out");
  EXPECT_DOUBLE_EQ(t["batch_wall_s"].get<double>(), 17.0);
  EXPECT_EQ(t["invocation_count"], 4);
  EXPECT_EQ(t["invocations"][0]["file"], "batches.json");
  EXPECT_EQ(t["invocations"][1]["shard"], "1/3");
  EXPECT_EQ(t["invocations"][1]["file"], "batches/" + files[0]);
  EXPECT_EQ(t["invocations"][1]["jobs"], 4);
  std::ofstream(dir / "out" / "batches" / "shard-3-of-3-broken.json") << "{\"invocations\": 7}";
  EXPECT_THROW(writeTiming(e, runs, dir / "out", 0.0), std::runtime_error);
}

TEST(ShardTest, ParsesKOfN) {
  const auto ok = parseShard("2/3");
  EXPECT_TRUE(ok.problem.empty());
  EXPECT_EQ(ok.value.index, 2u);
  EXPECT_EQ(ok.value.count, 3u);
  EXPECT_EQ(parseShard("10000/10000").value.index, 10000u);
  EXPECT_EQ(shardName(parseShard("007/12").value), "7/12");
  for (const auto& [text, problem] :
       std::vector<std::pair<std::string, std::string>>{{"0/3", "K must be from 1 to N (3)"},
                                                        {"4/3", "K must be from 1 to N (3)"},
                                                        {"99999999999999999999999/3", "K must be from 1 to N (3)"},
                                                        {"1/0", "N must be from 1 to 10000"},
                                                        {"1/10001", "N must be from 1 to 10000"},
                                                        {"1/99999999999999999999999", "N must be from 1 to 10000"},
                                                        {"3", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {"a/b", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {"-1/3", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {"1/2/3", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {" 1/3", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {"/3", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"},
                                                        {"", "must be K/N (shard K of N, 1 <= K <= N <= 10000)"}}) {
    EXPECT_EQ(parseShard(text).problem, problem) << text;
  }
}

// Run i of the plan goes to shard (i mod N) + 1: every run in exactly one shard, the shards
// interleaved (each gets its share of every configuration and method), in plan order.
TEST_F(ExperimentTest, ShardsSliceThePlanInterleaved) {
  const auto e = loadExperiment(write("s.yaml",
                                      "name: s\nruns: 5\nmethods: [grf, gradient]\nconfigurations:\n"
                                      "  - {name: a, scenario: small.yaml}\n  - {name: b, scenario: small.yaml}\n"));
  const auto plan = planRuns(e, dir / "out");
  ASSERT_EQ(plan.size(), 20u);
  EXPECT_EQ(shardOf(0, 3), 1u);
  EXPECT_EQ(shardOf(1, 3), 2u);
  EXPECT_EQ(shardOf(2, 3), 3u);
  EXPECT_EQ(shardOf(3, 3), 1u);
  EXPECT_EQ(shardOf(19, 1), 1u);
  for (const std::uint32_t n : {1u, 3u, 7u, 20u, 25u}) {
    std::map<fs::path, int> seen;
    std::size_t largest = 0, smallest = plan.size();
    for (std::uint32_t k = 1; k <= n; ++k) {
      const auto slice = shardRuns(plan, Shard{k, n});
      largest = std::max(largest, slice.size());
      smallest = std::min(smallest, slice.size());
      for (std::size_t j = 0; j < slice.size(); ++j) {
        ++seen[slice[j].dir];
        ASSERT_LT(k - 1 + j * n, plan.size()) << k << "/" << n;
        EXPECT_EQ(slice[j].dir, plan[k - 1 + j * n].dir) << k << "/" << n;  // in plan order
      }
    }
    EXPECT_EQ(seen.size(), plan.size()) << n;
    for (const auto& [run, count] : seen) EXPECT_EQ(count, 1) << run << " in " << count << " shards of " << n;
    EXPECT_LE(largest - smallest, 1u) << n;  // as even as the plan allows
  }
  // 3 shards of 20 runs: each has runs of both configurations and both methods.
  for (std::uint32_t k = 1; k <= 3; ++k) {
    std::set<std::string> kinds;
    for (const auto& r : shardRuns(plan, Shard{k, 3})) kinds.insert(r.configuration + "/" + r.method);
    EXPECT_EQ(kinds.size(), 4u) << k;
  }
  // The slice depends only on the plan and N: the same plan elsewhere gives the same runs.
  const auto again = shardRuns(planRuns(e, dir / "out"), Shard{2, 3});
  const auto first = shardRuns(plan, Shard{2, 3});
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t j = 0; j < first.size(); ++j) EXPECT_EQ(again[j].dir, first[j].dir);
}

}  // namespace
}  // namespace grf::experiments
