// The outputs of a run as grf-sim and grf-monitor write them (grf/run_recorder.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "grf/run_recorder.hpp"
#include "grf/scenario.hpp"
#include "grf/world.hpp"
#include "text_files.hpp"

namespace grf {
namespace {

namespace fs = std::filesystem;

std::size_t lines(const fs::path& p) {
  const std::string s = test::readFile(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

struct RecorderFixture : ::testing::Test {
  fs::path dir = fs::path(::testing::TempDir()) / ("grf-recorder-" + std::to_string(::getpid()));
  Scenario sc = parseScenario("", "--set", {"groups.count=2", "groups.size=3"});
  void TearDown() override { fs::remove_all(dir); }
  SwarmMetrics metricsOf(std::uint64_t step, int clusters) {
    SwarmMetrics m;
    m.step = step;
    m.clusters = clusters;
    m.group_clusters.assign(2, 1);
    m.group_cohesion.assign(2, 0.5);
    m.group_velocity_error.assign(2, 0.0);
    return m;
  }
};

TEST_F(RecorderFixture, WritesEveryOutputOfARun) {
  RecorderOptions o;
  o.out_dir = dir.string();
  o.trajectory = true;
  RunRecorder r(sc, o);
  SwarmState state = initialState(sc);
  ASSERT_TRUE(fs::exists(dir / "scenario.yaml"));
  for (std::uint64_t t = 0; t < 4; ++t) {
    state.step = t;
    r.record(state, metricsOf(t, t < 2 ? 3 : 2));
  }
  const RunSummary s = r.summarize(state, metricsOf(3, 2), 2.0, false);
  EXPECT_EQ(s.steps, 3u);
  EXPECT_EQ(s.min_clusters, 2);
  EXPECT_EQ(s.first_step_at_groups, 2u);
  EXPECT_FALSE(s.recording) << "grf-sim's summary has no recording section";
  EXPECT_DOUBLE_EQ(s.robot_steps_per_s, 3.0 * 6 / 2.0);
  r.finish(s, state, metricsOf(3, 2));
  EXPECT_EQ(lines(dir / "metrics.csv"), 1u + 4u);
  EXPECT_EQ(lines(dir / "trajectory.csv"), 1u + 4u * 6u);
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "snapshot.svg"));
}

TEST_F(RecorderFixture, EveryNthMetricsRowAndAlwaysTheLast) {
  RecorderOptions o;
  o.out_dir = dir.string();
  o.metrics_every = 3;
  o.snapshot_steps = {2};
  RunRecorder r(sc, o);
  SwarmState state = initialState(sc);
  for (std::uint64_t t = 0; t <= 4; ++t) {
    state.step = t;
    r.record(state, metricsOf(t, 2));
  }
  r.finish(r.summarize(state, metricsOf(4, 2), 1.0, false), state, metricsOf(4, 2));
  EXPECT_EQ(lines(dir / "metrics.csv"), 1u + 3u) << "steps 0, 3 and the last, 4";
  EXPECT_TRUE(fs::exists(dir / "snapshot-2.svg"));
}

TEST_F(RecorderFixture, RecordingCountsStalePosesAndTheFirstStep) {
  RecorderOptions o;
  o.out_dir = dir.string();
  o.trajectory = true;
  o.stale_column = true;
  o.recording = true;
  RunRecorder r(sc, o);
  SwarmState state = initialState(sc);
  std::vector<bool> stale(6, false);
  state.step = 10;
  r.record(state, metricsOf(10, 2), &stale);
  stale[1] = stale[4] = true;
  state.step = 11;
  r.record(state, metricsOf(11, 2), &stale);
  const RunSummary s = r.summarize(state, metricsOf(11, 2), 1.0, true, 7);
  ASSERT_TRUE(s.recording);
  EXPECT_EQ(s.recording->first_step, 10u);
  EXPECT_EQ(s.recording->missing_poses, 2u);
  EXPECT_EQ(s.recording->stale_steps, 1u);
  EXPECT_EQ(s.recording->rejected_samples, 7u);
  r.finish(s, state, metricsOf(11, 2));
  EXPECT_NE(test::readFile(dir / "trajectory.csv").find("stale"), std::string::npos);
  EXPECT_NE(test::readFile(dir / "summary.json").find("\"missing_poses\": 2"), std::string::npos)
      << test::readFile(dir / "summary.json");
}

TEST_F(RecorderFixture, NothingWrittenWithoutADirectory) {
  RunRecorder r(sc, RecorderOptions{});
  SwarmState state = initialState(sc);
  r.record(state, metricsOf(0, 2));
  r.finish(r.summarize(state, metricsOf(0, 2), 0.0, false), state, metricsOf(0, 2));
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(RecorderFixture, SummaryReadsBackAsWritten) {
  RecorderOptions o;
  o.out_dir = dir.string();
  o.recording = true;
  RunRecorder r(sc, o);
  SwarmState state = initialState(sc);
  r.record(state, metricsOf(0, 2));
  const RunSummary s = r.summarize(state, metricsOf(0, 2), 0.25, true, 3);
  r.finish(s, state, metricsOf(0, 2));
  const RunSummary back = readSummaryJson((dir / "summary.json").string());
  EXPECT_EQ(summaryLine(back, true), summaryLine(s, true));
  EXPECT_EQ(back.controller, "grf");
  ASSERT_TRUE(back.recording);
  EXPECT_EQ(back.recording->rejected_samples, 3u);
  EXPECT_EQ(back.first_step_at_groups, s.first_step_at_groups);
}

TEST_F(RecorderFixture, BadSummaryFileIsNamed) {
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{\"scenario\": \"x\"}";
  try {
    readSummaryJson((dir / "summary.json").string());
    FAIL() << "a summary without its keys must not read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readSummaryJson((dir / "none.json").string()), std::runtime_error);
}

TEST(SummaryLine, SaysWhatTheRunDid) {
  RunSummary s;
  s.scenario = "default";
  s.seed = 3;
  s.steps = 2000;
  s.robots = 18;
  s.groups = 3;
  s.min_clusters = 3;
  s.first_step_at_groups = 812;
  s.wall_s = 1.5;
  s.robot_steps_per_s = 24000;
  EXPECT_EQ(summaryLine(s, false),
            "default seed 3: 2000 steps, 18 robots, 3 groups, min clusters 3, groups reached at step 812, 1.50 s");
  s.interrupted = true;
  s.first_step_at_groups.reset();
  EXPECT_EQ(
      summaryLine(s, true),
      "default seed 3: 2000 steps, 18 robots, 3 groups, min clusters 3, 1.50 s, 2.4e+04 robot-steps/s (41.667 us per "
      "robot-step) [interrupted]");
}

}  // namespace
}  // namespace grf
