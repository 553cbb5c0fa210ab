// A finished run read back for replay (grf/view/recorded_run.hpp): the committed tiny run, the
// frames by step and stride, and every kind of bad file named with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "grf/view/recorded_run.hpp"

namespace grf::view {
namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(GRF_SOURCE_DIR) + "/tests/view/data/tiny-run";

TEST(RecordedRun, LoadsTheCommittedTinyRun) {
  const RecordedRun run = RecordedRun::load(kTiny);
  EXPECT_EQ(run.robots(), 6u);
  EXPECT_EQ(run.firstStep(), 0u);
  EXPECT_EQ(run.lastStep(), 120u);
  EXPECT_EQ(run.frameCount(), 121u);
  EXPECT_EQ(run.stride(), 1u);
  EXPECT_EQ(run.metricsCsv().rfind("step,clusters,", 0), 0u);
}

TEST(RecordedRun, FramesByStrideWithinTheRun) {
  const RecordedRun run = RecordedRun::load(kTiny);
  auto j = nlohmann::json::parse(run.framesJson(10, 4, 25));
  ASSERT_EQ(j["frames"].size(), 4u);
  EXPECT_EQ(j["frames"][0]["step"], 10);
  EXPECT_EQ(j["frames"][3]["step"], 85);
  EXPECT_EQ(j["frames"][0]["x"].size(), 6u);
  j = nlohmann::json::parse(run.framesJson(110, 100, 5));  // runs out at the last step
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["frames"][2]["step"], 120);
  j = nlohmann::json::parse(run.framesJson(500, 10, 1));
  EXPECT_TRUE(j["frames"].empty());
}

TEST(RecordedRun, TheFramesAreTheTrajectorysValues) {
  const RecordedRun run = RecordedRun::load(kTiny);
  std::ifstream in(kTiny + "/trajectory.csv");
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);  // step 0, robot 0
  const auto j = nlohmann::json::parse(run.framesJson(0, 1, 1))["frames"][0];
  const double x = std::stod(line.substr(line.find(',', line.find(',', line.find(',') + 1) + 1) + 1));
  EXPECT_NEAR(j["x"][0].get<double>(), x, 5e-5);
}

class BadRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("grf-bad-run-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    fs::copy_file(kTiny + "/scenario.yaml", dir_ / "scenario.yaml");
    fs::copy_file(kTiny + "/metrics.csv", dir_ / "metrics.csv");
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The tiny run's trajectory with line `lineno` (1 = header) replaced by `text`.
  void writeTrajectoryWith(int lineno, const std::string& text) {
    std::ifstream in(kTiny + "/trajectory.csv");
    std::ofstream out(dir_ / "trajectory.csv");
    std::string line;
    for (int k = 1; std::getline(in, line); ++k) out << (k == lineno ? text : line) << "\n";
  }
  std::string loadError() {
    try {
      RecordedRun::load(dir_.string());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(BadRun, EveryProblemNamesTheFileAndTheLine) {
  const std::string t = (dir_ / "trajectory.csv").string();
  struct Case {
    int line;
    std::string text, expect;
  };
  const Case cases[] = {
      {1, "step,x,y", ":1: unexpected header"},
      {3, "0,1,0,0.1,0.2,0.3", ":3: expected 7 fields"},
      {3, "0,2,0,0.1,0.2,0.3,0.4", ":3: robot 2 where robot 1 was expected"},
      {3, "0,1,1,0.1,0.2,0.3,0.4", ":3: robot 1 is in group 0 in scenario.yaml, not 1"},
      {4, "0,2,0,nan,0.2,0.3,0.4", ":4: 'nan' is not a finite number"},
      {8, "0,0,0,0.1,0.2,0.3,0.4", ":8: step 0 after step 0"},
      {9, "2,1,0,0.1,0.2,0.3,0.4", ":9: step 2 in the middle of step 1"},
  };
  for (const Case& c : cases) {
    writeTrajectoryWith(c.line, c.text);
    const std::string err = loadError();
    EXPECT_NE(err.find(t + c.expect), std::string::npos) << "line " << c.line << ": " << err;
  }
}

TEST_F(BadRun, MissingFilesAreNamed) {
  EXPECT_NE(loadError().find("trajectory.csv (record one with --trajectory"), std::string::npos) << loadError();
  fs::remove(dir_ / "metrics.csv");
  EXPECT_NE(loadError().find("metrics.csv"), std::string::npos) << loadError();
}

TEST_F(BadRun, ATruncatedLastStepIsAnError) {
  std::ifstream in(kTiny + "/trajectory.csv");
  std::ofstream out(dir_ / "trajectory.csv");
  std::string line;
  for (int k = 1; k <= 1 + 6 + 3 && std::getline(in, line); ++k) out << line << "\n";  // step 1 has 3 of 6 robots
  out.close();
  EXPECT_NE(loadError().find("the last step lists 3 of 6 robots"), std::string::npos) << loadError();
}

}  // namespace
}  // namespace grf::view
