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

GradientParams fullEnergy() {
  GradientParams gp;
  gp.energy = GradientEnergy::Full;
  return gp;
}

TEST(GradientController, FullEnergyMovesDownhillAndIsDeterministic) {
  const ModelParams mp;
  GradientController gc(mp, fullEnergy());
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

TEST(GradientController, FullEnergyStaysPutAtALocalMinimum) {
  // Alone and already at full speed along a diagonal corner of the box: the gradient of the
  // drive term points outside the box, so the speed limit keeps the velocity where it is.
  const ModelParams mp;
  GradientController gc(mp, fullEnergy());
  Neighbourhood nb;
  nb.own_velocity = {1.0, 1.0};
  const Vec2 v = gc.nextVelocity(nb);
  EXPECT_DOUBLE_EQ(v.x, 1.0);
  EXPECT_DOUBLE_EQ(v.y, 1.0);
}

// The potential U of the pair as its robots move: two robots, one step of each, by hand.
TEST(GradientController, PotentialMovesDownhillTowardsAGroupMate) {
  const ModelParams mp;
  GradientController gc(mp, GradientParams{});
  Neighbourhood nb;
  nb.own_velocity = {0.3, 0.0};  // ignored: the potential depends on positions only
  nb.neighbours.push_back({1, 0, {0.45, 0.0}, {0.0, 0.0}});
  const Vec2 v = gc.nextVelocity(nb);
  EXPECT_GT(v.x, 0.0) << "a group mate in range attracts";
  EXPECT_NEAR(v.y, 0.0, 1e-9);
  EnergyModel em(mp);
  em.prepare(nb);
  double ux[2] = {0.0, v.x}, uy[2] = {0.0, v.y}, u[2];
  em.potentials(ux, uy, 2, u);
  EXPECT_LT(u[1], u[0]) << "the step lowers U";
  const Vec2 again = gc.nextVelocity(nb);
  EXPECT_EQ(v.x, again.x);
  EXPECT_EQ(v.y, again.y);
}

TEST(GradientController, PotentialPushesAwayFromAnotherGroupAndAWall) {
  const ModelParams mp;
  GradientController gc(mp, GradientParams{});
  Neighbourhood other;
  other.neighbours.push_back({1, 1, {0.0, 0.2}, {0.0, 0.0}});
  EXPECT_LT(gc.nextVelocity(other).y, 0.0);
  Neighbourhood wall;
  wall.obstacles.segments.push_back({{-1.0, 0.2}, {1.0, 0.2}, true});  // a wall 0.2 m above
  EXPECT_LT(gc.nextVelocity(wall).y, 0.0);
}

TEST(GradientController, PotentialBetweenAGroupMateAndAnotherGroup) {
  // Three robots on a line: a group mate 0.4 m to the right, a robot of another group 0.2 m to
  // the left. Both forces push right; with the other robot moved out of r_safe only the mate
  // pulls, less strongly.
  const ModelParams mp;
  GradientController gc(mp, GradientParams{});
  Neighbourhood both;
  both.neighbours.push_back({1, 0, {0.4, 0.0}, {0.0, 0.0}});
  both.neighbours.push_back({2, 1, {-0.2, 0.0}, {0.0, 0.0}});
  Neighbourhood mate_only;
  mate_only.neighbours.push_back({1, 0, {0.4, 0.0}, {0.0, 0.0}});
  mate_only.neighbours.push_back({2, 1, {-0.45, 0.0}, {0.0, 0.0}});  // beyond r_safe = 0.3 m: ignored
  const Vec2 vb = gc.nextVelocity(both), vm = gc.nextVelocity(mate_only);
  EXPECT_GT(vm.x, 0.0);
  EXPECT_GT(vb.x, vm.x) << "the other group's repulsion adds to the mate's attraction";
  EXPECT_NEAR(vb.y, 0.0, 1e-9);
}

TEST(GradientController, PotentialLeavesALonelyRobotWhereItIs) {
  // Nobody and nothing in range: the gradient is zero, the robot stays (the local minimum).
  GradientController gc(ModelParams{}, GradientParams{});
  Neighbourhood nb;
  nb.own_velocity = {0.5, 0.5};
  const Vec2 v = gc.nextVelocity(nb);
  EXPECT_EQ(v.x, 0.0);
  EXPECT_EQ(v.y, 0.0);
}

TEST(GradientController, PotentialSettlesAPairAtTheMinimumOfPhi) {
  // Two group mates 0.4 m apart with nothing else around, each descending on what it senses of
  // the other: they come to the distance where the pair potential Phi(k_pair d) is lowest and
  // stay there.
  const ModelParams mp;
  GradientController a(mp, GradientParams{}), b(mp, GradientParams{});
  Vec2 pa{-0.2, 0.0}, pb{0.2, 0.0}, va{0.0, 0.0}, vb{0.0, 0.0};
  for (int t = 0; t < 3000; ++t) {
    Neighbourhood na, nbh;
    na.own_velocity = va;
    na.neighbours.push_back({1, 0, pb - pa, vb - va});
    nbh.own_velocity = vb;
    nbh.neighbours.push_back({0, 0, pa - pb, va - vb});
    va = a.nextVelocity(na);
    vb = b.nextVelocity(nbh);
    pa = pa + va * mp.dt;
    pb = pb + vb * mp.dt;
  }
  const double d = std::hypot(pa.x - pb.x, pa.y - pb.y);
  const Potential phi(mp.potential);
  double best = 0.0, best_e = 1e300;
  for (double x = 0.01; x < 0.5; x += 1e-5) {
    const double e = phi(mp.pair_scale * x, mp.charge_same);
    if (e < best_e) best_e = e, best = x;
  }
  EXPECT_NEAR(d, best, 0.005) << "settled at " << d << " m, Phi is lowest at " << best << " m";
  EXPECT_LT(std::hypot(va.x, va.y), 1e-3) << "and at rest there";
}

double finalDistance(const std::string& groups, const std::string& extra = "") {
  Scenario s = parseScenario(
      "controller: global-potential\nsteps: 4000\narena: {half_width: 2.0}\ngroups: " + groups + "\n" + extra,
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
