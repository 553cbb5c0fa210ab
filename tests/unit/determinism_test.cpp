// Same seed, same run, bit for bit, whatever the number of threads; another seed differs.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"
#include "grf/simulation.hpp"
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

// Drives a Simulation through every order of phases a caller can ask for: steps with and
// without metrics, metrics asked for afterwards, and runs past the scenario's last step (no
// decisions ahead). Each state and each metrics record is written down as text, exactly.
std::string driveMixedPhases(const Scenario& s, unsigned threads) {
  Simulation sim(s, threads);
  std::ostringstream out;
  out.precision(17);
  const auto record = [&] {
    for (const RobotState& r : sim.state().robots)
      out << r.position.x << ' ' << r.position.y << ' ' << r.velocity.x << ' ' << r.velocity.y << '\n';
    const SwarmMetrics& m = sim.metrics();
    out << "m " << m.step << ' ' << m.clusters << ' ' << m.cohesion << ' ' << m.velocity_error << '\n';
  };
  record();
  for (std::uint64_t k = 0; k < s.steps + 3; ++k) {
    // The pattern's period (7) is prime to the parity of the velocities' two buffers.
    const std::uint64_t r = k % 7;
    sim.step(r == 0 || r == 4);
    if (r == 2 || r == 5 || r == 6) sim.computeMetrics();
    record();
  }
  return out.str();
}

TEST(Determinism, EveryOrderOfPhases) {
  // On more threads the workers keep their own copy of the state, integrated by themselves, and
  // start on the next step before the main thread asks for it (Simulation's early start); a
  // metrics-only phase in between must find the state it measures, not the one they ran ahead
  // to. The same states and metrics as one thread's, step by step.
  Scenario s = small();
  s.steps = 40;
  const std::string one = driveMixedPhases(s, 1);
  ASSERT_GT(one.size(), 40u * 24u * 40u);
  EXPECT_EQ(one, driveMixedPhases(s, 2));
  EXPECT_EQ(one, driveMixedPhases(s, 3));
  // A controller that keeps state of its robots does not start early: the same on threads too.
  Scenario pso = small("controller: pso-orca\n");
  pso.steps = 40;
  EXPECT_EQ(driveMixedPhases(pso, 1), driveMixedPhases(pso, 3));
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
