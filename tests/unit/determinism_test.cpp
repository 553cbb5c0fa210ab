// Same seed, same run, bit for bit, whatever the number of threads; another seed differs.
#include <gtest/gtest.h>

#include <filesystem>

#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"
#include "text_files.hpp"

namespace grf {
namespace {

std::string runTrajectory(const Scenario& s, unsigned threads, const std::string& tag) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("grf_determinism_" + tag);
  std::filesystem::remove_all(dir);
  SimRunOptions o;
  o.threads = threads;
  o.out_dir = dir.string();
  o.trajectory = true;
  runSimulation(s, o);
  return test::readFile(dir / "trajectory.csv");
}

Scenario small(const std::string& extra = "", const std::string& arena = "{half_width: 1.5}") {
  return parseScenario("name: det\nseed: 5\nsteps: 150\narena: " + arena + "\ngroups: {count: 3, size: 8}\n" + extra,
                       "<determinism>");
}

TEST(Determinism, ThreadCountDoesNotChangeTheTrajectory) {
  const Scenario s = small();
  const std::string one = runTrajectory(s, 1, "t1");
  ASSERT_GT(one.size(), 150u * 24u * 20u);
  EXPECT_EQ(one, runTrajectory(s, 2, "t2"));
  EXPECT_EQ(one, runTrajectory(s, 3, "t3"));
}

TEST(Determinism, RangesThatDoNotDivideTheRobotsOrAreEmpty) {
  // Each worker starts on a range of its own and then takes from the others' (Simulation::
  // takeRobots): 24 robots over 5 workers, and 4 robots over 7 (three ranges empty), decide
  // every robot once, as one thread does.
  const Scenario s = small();
  const std::string one = runTrajectory(s, 1, "u1");
  EXPECT_EQ(one, runTrajectory(s, 5, "u5"));
  const Scenario tiny = parseScenario(
      "name: det\nseed: 5\nsteps: 150\narena: {half_width: 1.0}\ngroups: {count: 2, size: 2}\n", "<determinism>");
  const std::string tiny_one = runTrajectory(tiny, 1, "v1");
  ASSERT_GT(tiny_one.size(), 150u * 4u * 20u);
  EXPECT_EQ(tiny_one, runTrajectory(tiny, 7, "v7"));
}

TEST(Determinism, AdaptiveStepToo) {
  // Each robot's sigma follows its own past (one sampler per robot): still the same run on
  // any number of threads, and another run than the fixed step's.
  const Scenario s = small("sampler: {proposal: adaptive}\n");
  const std::string one = runTrajectory(s, 1, "a1");
  EXPECT_EQ(one, runTrajectory(s, 3, "a3"));
  EXPECT_NE(one, runTrajectory(small(), 1, "a0"));
}

TEST(Determinism, WithNoiseAndObstaclesToo) {
  const Scenario s =
      small("noise: {level: 0.06}\n", "{half_width: 1.5, obstacles: [{circle: {x: 0.0, y: 0.0, radius: 0.3}}]}");
  EXPECT_EQ(runTrajectory(s, 1, "n1"), runTrajectory(s, 2, "n2"));
}

TEST(Determinism, AnotherSeedDiffers) {
  Scenario a = small();
  Scenario b = small();
  b.seed = 6;
  EXPECT_NE(runTrajectory(a, 2, "s5"), runTrajectory(b, 2, "s6"));
}

TEST(Determinism, RepeatedRunsIdentical) {
  const Scenario s = small("noise: {level: 0.02, mode: per_robot}\n");
  EXPECT_EQ(runTrajectory(s, 2, "r1"), runTrajectory(s, 2, "r2"));
}

}  // namespace
}  // namespace grf
