// The protocol's JSON pieces (grf/view/view_json.hpp): valid JSON, the fields the page reads,
// the rounding, and what JSON cannot hold.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "grf/view/view_json.hpp"

namespace grf::view {
namespace {

Scenario smallScenario() {
  Scenario s;
  s.name = "tiny \"one\"";
  s.group_sizes = {2, 3};
  s.arena_half_width = 1.5;
  s.steps = 40;
  s.obstacles.segments.push_back(Segment{{-0.5, 0.0}, {0.5, 0.25}, false});
  s.obstacles.circles.push_back(Circle{{0.2, -0.3}, 0.1});
  return s;
}

TEST(ViewJson, SceneHasTheFieldsThePageReads) {
  const auto j = nlohmann::json::parse(sceneJson(smallScenario(), "run-7", "lockstep"));
  EXPECT_EQ(j["name"], "tiny \"one\"");
  EXPECT_EQ(j["run_id"], "run-7");
  EXPECT_EQ(j["mode"], "lockstep");
  EXPECT_EQ(j["robots"], 5);
  EXPECT_EQ(j["groups"], 2);
  EXPECT_EQ(j["group_of"], (std::vector<int>{0, 0, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(j["half_width"].get<double>(), 1.5);
  EXPECT_EQ(j["steps"], 40);
  ASSERT_EQ(j["segments"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["segments"][0][3].get<double>(), 0.25);
  ASSERT_EQ(j["circles"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["circles"][0][2].get<double>(), 0.1);
}

TEST(ViewJson, FrameRoundsToATenthOfAMillimetreAndMarksStale) {
  SwarmState s;
  s.step = 12;
  s.robots = {RobotState{0, 0, {0.123456, -0.00001}, {1.0, -2.5}}, RobotState{1, 1, {-3.99996, 2.0}, {0.0, 0.0}}};
  std::vector<bool> stale{false, true};
  std::string out;
  appendFrameJson(out, s, &stale);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["step"], 12);
  EXPECT_DOUBLE_EQ(j["x"][0].get<double>(), 0.1235);
  EXPECT_DOUBLE_EQ(j["x"][1].get<double>(), -4.0);
  EXPECT_EQ(out.find("-0,"), std::string::npos) << out;  // -0.00001 rounds to 0, not -0
  EXPECT_DOUBLE_EQ(j["vy"][0].get<double>(), -2.5);
  EXPECT_EQ(j["stale"], (std::vector<int>{0, 1}));
  out.clear();
  appendFrameJson(out, s, nullptr);
  EXPECT_EQ(nlohmann::json::parse(out)["stale"], (std::vector<int>{0, 0}));
}

TEST(ViewJson, NonFiniteValuesStayValidJson) {
  SwarmState s;
  s.robots = {RobotState{0, 0, {std::nan(""), 1.0}, {INFINITY, 0.0}}};
  std::string out;
  appendFrameJson(out, s, nullptr);
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["x"][0].is_null());
  EXPECT_TRUE(j["vx"][0].is_null());
}

TEST(ViewJson, MetricsAndStrings) {
  SwarmMetrics m;
  m.step = 3;
  m.clusters = 4;
  m.cohesion = 0.5;
  m.velocity_error = 0.25;
  m.collisions = 1;
  std::string out;
  appendMetricsJson(out, m);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["clusters"], 4);
  EXPECT_EQ(j["collisions"], 1);
  out.clear();
  appendJsonString(out, "a\"b\\c\n\x01");
  EXPECT_EQ(nlohmann::json::parse(out).get<std::string>(), "a\"b\\c\n\x01");
}

}  // namespace
}  // namespace grf::view
