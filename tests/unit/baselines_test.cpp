// The baseline controllers on crafted two- and three-robot situations.
#include <gtest/gtest.h>

#include <cmath>

#include "grf/energy.hpp"
#include "grf/global_potential_controller.hpp"
#include "grf/gradient_controller.hpp"
#include "grf/scenario.hpp"
#include "grf/simulation.hpp"

namespace grf {
namespace {

TEST(GradientController, MovesDownhillAndIsDeterministic) {
  const ModelParams mp;
  GradientParams gp;
  GradientController gc(mp, gp);
  Neighbourhood nb;
  nb.own_velocity = {0.2, -0.1};
  nb.neighbours.push_back({1, 0, {0.28, 0.05}, {0.0, 0.0}});
  nb.neighbours.push_back({2, 1, {-0.1, 0.25}, {0.1, 0.0}});
  const Vec2 v1 = gc.nextVelocity(nb);
  EnergyModel em(mp);
  em.prepare(nb);
  EXPECT_LT(em.energy(v1), em.energy(nb.own_velocity));
  const Vec2 v2 = gc.nextVelocity(nb);
  EXPECT_EQ(v1.x, v2.x);
  EXPECT_EQ(v1.y, v2.y);
}

TEST(GradientController, StaysPutAtALocalMinimum) {
  // Alone and already at full speed along a diagonal corner of the box: the gradient of the
  // drive term points outside the box, so the speed limit keeps the velocity where it is.
  const ModelParams mp;
  GradientController gc(mp, GradientParams{});
  Neighbourhood nb;
  nb.own_velocity = {1.0, 1.0};
  const Vec2 v = gc.nextVelocity(nb);
  EXPECT_DOUBLE_EQ(v.x, 1.0);
  EXPECT_DOUBLE_EQ(v.y, 1.0);
}

double finalDistance(const std::string& groups, const std::string& extra = "") {
  Scenario s = parseScenario("controller: global-potential\nsteps: 4000\narena: {half_width: 2.0}\ngroups: " + groups +
                                 "\n" + extra,
                             "<baseline>");
  Simulation sim(s, 1);
  for (std::uint64_t t = 0; t < s.steps; ++t) sim.step();
  const auto& r = sim.state().robots;
  return std::hypot(r[0].position.x - r[1].position.x, r[0].position.y - r[1].position.y);
}

TEST(GlobalPotentialController, GroupMatesSettleAtTheEquilibriumDistance) {
  EXPECT_NEAR(finalDistance("{sizes: [2]}"), GlobalPotentialParams{}.same_distance, 0.01);
  EXPECT_NEAR(finalDistance("{sizes: [2]}", "global_potential: {same_distance: 0.5}"), 0.5, 0.01);
}

TEST(GlobalPotentialController, OtherGroupsKeepAtLeastTheirDistance) {
  EXPECT_GE(finalDistance("{sizes: [1, 1]}", "init: {spread: 0.1}"), GlobalPotentialParams{}.other_distance - 0.01);
}

TEST(GlobalPotentialController, SeesEveryRobotWhateverTheRange) {
  // Three group mates far beyond sensing range still gather.
  Scenario s = parseScenario("controller: global-potential\nsteps: 3000\ngroups: {sizes: [3]}\n", "<baseline>");
  Simulation sim(s, 1);
  for (std::uint64_t t = 0; t < s.steps; ++t) sim.step();
  EXPECT_EQ(sim.metrics().clusters, 1);
}

}  // namespace
}  // namespace grf
