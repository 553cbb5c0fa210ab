// The energy of hand-built neighbourhoods, one rule at a time (grf-model.md).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grf/energy.hpp"
#include "grf/obstacles.hpp"
#include "grf/random.hpp"

namespace grf {
namespace {

class EnergyTest : public ::testing::Test {
 protected:
  ModelParams mp;
  Potential phi{mp.potential};

  Neighbourhood alone(Vec2 own = {0.0, 0.0}) {
    Neighbourhood nb;
    nb.self_id = 0;
    nb.self_group = 0;
    nb.own_velocity = own;
    return nb;
  }
  // The kinetic terms for consensus vector g (already limited) and mass.
  double kinetic(Vec2 u, Vec2 g, double mass) const {
    return 0.5 * mass * (g.x * g.x + g.y * g.y + mp.kinetic_floor) +
           0.5 * mass * (mp.max_speed - (u.x * u.x + u.y * u.y));
  }
};

TEST_F(EnergyTest, AloneOnlyKineticTerms) {
  EnergyModel em(mp);
  const Neighbourhood nb = alone();
  em.prepare(nb);
  const Vec2 u{0.6, -0.3};
  EXPECT_DOUBLE_EQ(em.energy(u), kinetic(u, {0, 0}, mp.mass));
  // The drive term uses |u|^2: faster candidates have lower energy.
  EXPECT_LT(em.energy({1.0, 0.0}), em.energy({0.5, 0.0}));
}

TEST_F(EnergyTest, SameGroupWithinSafeRangeAddsPairOnly) {
  EnergyModel em(mp);
  Neighbourhood nb = alone();
  nb.neighbours.push_back({1, 0, {0.2, 0.0}, {0.0, 0.0}});  // same group, still
  em.prepare(nb);
  const Vec2 u{0.0, 0.0};
  const double d = 0.2;  // predicted distance (both still)
  EXPECT_NEAR(em.energy(u), phi(mp.pair_scale * d, mp.charge_same) + kinetic(u, {0, 0}, mp.mass), 1e-12);
}

TEST_F(EnergyTest, SameGroupBetweenSafeAndLambdaAccumulatesConsensus) {
  EnergyModel em(mp);
  Neighbourhood nb = alone({0.1, 0.0});
  // Neighbour at 0.4 m moving at (0.5, 0.2) absolute: relative velocity (0.4, 0.2).
  nb.neighbours.push_back({3, 0, {0.4, 0.0}, {0.4, 0.2}});
  em.prepare(nb);
  const Vec2 u{0.2, 0.1};
  const Vec2 vj{0.5, 0.2};
  const Vec2 p = u * mp.dt;
  const Vec2 pj = Vec2{0.4, 0.0} + vj * mp.dt;
  const double d = std::hypot(p.x - pj.x, p.y - pj.y);
  ASSERT_GT(d, mp.safe_range);
  ASSERT_LT(d, mp.sensing_range);
  const Vec2 g = vj - u;
  const double expected = phi(mp.pair_scale * d, mp.charge_same) + kinetic(u, g, 2 * mp.mass);
  EXPECT_NEAR(em.energy(u), expected, 1e-12);
}

TEST_F(EnergyTest, ConsensusVectorIsSpeedLimited) {
  EnergyModel em(mp);
  Neighbourhood nb = alone({0.0, 0.0});
  // Two group mates at 0.4 m both moving fast in +x: G = 2 * (1, 0) - 2u, box-limited at 1.
  nb.neighbours.push_back({1, 0, {0.0, 0.4}, {1.0, 0.0}});
  nb.neighbours.push_back({2, 0, {0.0, -0.4}, {1.0, 0.0}});
  em.prepare(nb);
  const Vec2 u{-0.5, 0.0};
  double pair = 0.0;
  for (double y : {0.4, -0.4}) {
    const Vec2 pj = Vec2{0.0, y} + Vec2{1.0, 0.0} * mp.dt;
    pair += phi(mp.pair_scale * std::hypot(u.x * mp.dt - pj.x, -pj.y), mp.charge_same);
  }
  EXPECT_NEAR(em.energy(u), pair + kinetic(u, {1.0, 0.0}, 3 * mp.mass), 1e-12);  // |G| = 3 limited to 1
}

TEST_F(EnergyTest, GroupMateOutOfRangeGivesBreakEnergy) {
  EnergyModel em(mp);
  Neighbourhood nb = alone();
  nb.neighbours.push_back({1, 0, {0.499, 0.0}, {0.0, 0.0}});
  nb.neighbours.push_back({2, 1, {0.0, 0.28}, {0.0, 0.0}});  // another group within r_safe: replaced too
  em.prepare(nb);
  // Moving away pushes the mate past lambda: the pair and kinetic terms become E_break.
  EXPECT_DOUBLE_EQ(em.energy({-1.0, 0.0}), mp.break_energy);
  // Moving towards it keeps contact: a normal energy.
  EXPECT_LT(em.energy({1.0, 0.0}), 1000.0);
}

TEST_F(EnergyTest, OtherGroupSkippedBeyondSafeRange) {
  EnergyModel em(mp);
  const Vec2 u{0.3, 0.0};
  Neighbourhood far = alone();
  far.neighbours.push_back({1, 1, {0.0, 0.35}, {0.0, 0.0}});
  em.prepare(far);
  const double e_far = em.energy(u);
  EXPECT_DOUBLE_EQ(e_far, kinetic(u, {0, 0}, mp.mass));
  Neighbourhood near = alone();
  near.neighbours.push_back({1, 1, {0.0, 0.25}, {0.0, 0.0}});
  em.prepare(near);
  const double d = std::hypot(u.x * mp.dt, 0.25);
  EXPECT_NEAR(em.energy(u), phi(mp.pair_scale * d, mp.charge_other) + kinetic(u, {0, 0}, mp.mass), 1e-12);
}

TEST_F(EnergyTest, ObstaclePointsAdd) {
  EnergyModel em(mp);
  Neighbourhood nb = alone();
  nb.obstacles.segments.push_back({{0.2, -1.0}, {0.2, 1.0}, true});  // a wall 0.2 m to the right
  em.prepare(nb);
  const Vec2 u{0.0, 0.0};
  std::vector<Vec2> pts;
  sampleObstaclePoints(nb.obstacles, {0, 0}, mp.obstacle_range, mp.obstacle_spacing, pts);
  ASSERT_EQ(pts.size(), 6u);  // chord +-0.2236: 2 ends + 4 inside
  double obs = 0.0;
  for (const Vec2& o : pts) obs += phi(std::hypot(o.x, o.y) * mp.obstacle_scale, mp.charge_obstacle);
  EXPECT_NEAR(em.obstacleEnergy(u), obs, 1e-9);
  EXPECT_NEAR(em.energy(u), obs + kinetic(u, {0, 0}, mp.mass), 1e-9);
  // Moving towards the wall costs more than moving away.
  EXPECT_GT(em.energy({1.0, 0.0}), em.energy({-1.0, 0.0}));
}

TEST_F(EnergyTest, ObstacleTermStillAddsToBreakEnergy) {
  EnergyModel em(mp);
  Neighbourhood nb = alone();
  nb.obstacles.segments.push_back({{0.2, -1.0}, {0.2, 1.0}, true});
  nb.neighbours.push_back({1, 0, {-0.499, 0.0}, {0.0, 0.0}});
  em.prepare(nb);
  const Vec2 u{1.0, 0.0};
  EXPECT_NEAR(em.energy(u), em.obstacleEnergy(u) + mp.break_energy, 1e-9);
}

TEST_F(EnergyTest, NeighbourOrderDoesNotChangeTheResult) {
  EnergyModel em(mp);
  Neighbourhood a = alone({0.2, 0.1});
  RandomStream rs(5, 0, 0, Purpose::Proposal);
  for (std::uint32_t j = 1; j <= 12; ++j)
    a.neighbours.push_back(
        {j, j % 3, {rs.uniform(-0.5, 0.5), rs.uniform(-0.5, 0.5)}, {rs.uniform(-1, 1), rs.uniform(-1, 1)}});
  Neighbourhood b = a;
  std::reverse(b.neighbours.begin(), b.neighbours.end());
  em.prepare(a);
  const double ea = em.energy({0.3, -0.7});
  em.prepare(b);
  EXPECT_EQ(ea, em.energy({0.3, -0.7}));  // bit for bit
}

TEST_F(EnergyTest, BatchEqualsOneByOne) {
  EnergyModel em(mp);
  Neighbourhood nb = alone({0.2, 0.1});
  RandomStream rs(9, 0, 0, Purpose::Proposal);
  for (std::uint32_t j = 1; j <= 9; ++j)
    nb.neighbours.push_back(
        {j, j % 2, {rs.uniform(-0.5, 0.5), rs.uniform(-0.5, 0.5)}, {rs.uniform(-1, 1), rs.uniform(-1, 1)}});
  nb.obstacles.segments.push_back({{0.25, -1.0}, {0.25, 1.0}, true});
  em.prepare(nb);
  std::vector<double> ux(37), uy(37), batch(37);
  for (std::size_t k = 0; k < ux.size(); ++k) ux[k] = rs.uniform(-1, 1), uy[k] = rs.uniform(-1, 1);
  em.energies(ux.data(), uy.data(), ux.size(), batch.data());
  for (std::size_t k = 0; k < ux.size(); ++k) EXPECT_EQ(batch[k], em.energy({ux[k], uy[k]})) << k;
}

// Robots of another group are left out of a batch when they are beyond r_safe of every
// candidate, judged from the batch's largest offset: wherever the farthest candidate is in the
// batch (in a whole block of eight or in the rest), a robot within r_safe of it alone still
// counts, as it does when that candidate is evaluated by itself.
TEST_F(EnergyTest, FarthestCandidateKeepsItsOtherGroupNeighbour) {
  EnergyModel em(mp);
  const double far_speed = mp.max_speed;
  Neighbourhood nb = alone();
  // Straight ahead of the far candidate's offset, just inside r_safe of it and beyond r_safe
  // (plus the others' offsets) of every other candidate.
  nb.neighbours.push_back({1, 1, {far_speed * mp.dt + mp.safe_range - 0.005, 0.0}, {0.0, 0.0}});
  em.prepare(nb);
  for (const std::size_t n : {1u, 7u, 8u, 9u, 17u, 37u}) {
    for (std::size_t far = 0; far < n; ++far) {
      std::vector<double> ux(n, 0.05), uy(n, 0.0), batch(n);
      ux[far] = far_speed;
      em.energies(ux.data(), uy.data(), n, batch.data());
      const double alone_energy = em.energy({far_speed, 0.0});
      ASSERT_EQ(batch[far], alone_energy) << "n " << n << " far " << far;
      ASSERT_NE(alone_energy, kinetic({far_speed, 0.0}, {0, 0}, mp.mass));  // the neighbour counts
    }
  }
}

// The group mates' loop has an AVX-512 form (used where the CPU has it and the inputs are
// bounded) and the portable one: energies and potentials must be the same bits from both, with
// mates beyond lambda (E_break; and left out of the potentials), exactly at r_safe and lambda,
// robots of the other group, and unbounded inputs (the fast form must step aside).
TEST_F(EnergyTest, MateLoopsGiveTheSameBits) {
  EnergyModel fast(mp), portable(mp);
  portable.setMateLoop(MateLoop::Portable);
  RandomStream rs(21, 0, 0, Purpose::Proposal);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  std::size_t broken = 0, compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Neighbourhood nb = alone({rs.uniform(-0.5, 0.5), rs.uniform(-0.5, 0.5)});
    const auto count = static_cast<std::uint32_t>(1 + trial % 12);
    for (std::uint32_t j = 1; j <= count; ++j) {
      const std::uint32_t group = rs.uniform() < 0.75 ? 0u : 1u;
      Vec2 p{rs.uniform(-0.75, 0.75), rs.uniform(-0.75, 0.75)}, v{rs.uniform(-1, 1), rs.uniform(-1, 1)};
      if (trial % 7 == 0) {  // exactly at r_safe or lambda from a still candidate at the origin
        p = {j % 2 ? mp.safe_range : mp.sensing_range, 0.0};
        v = {-nb.own_velocity.x, -nb.own_velocity.y};  // absolute velocity 0: no prediction offset
      }
      nb.neighbours.push_back({j, group, p, v});
    }
    if (trial % 500 == 499) nb.neighbours.push_back({99, 0, {1e200, 0.0}, {0.0, 0.0}});  // unbounded
    fast.prepare(nb);
    portable.prepare(nb);
    const std::size_t n = 1 + static_cast<std::size_t>(trial) % 37;
    std::vector<double> ux(n), uy(n);
    for (std::size_t k = 0; k < n; ++k) {
      ux[k] = trial % 7 == 0 && k == 0 ? 0.0 : rs.uniform(-1, 1);
      uy[k] = trial % 7 == 0 && k == 0 ? 0.0 : rs.uniform(-1, 1);
    }
    std::vector<double> a(n), b(n);
    fast.energies(ux.data(), uy.data(), n, a.data());
    portable.energies(ux.data(), uy.data(), n, b.data());
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(bits(a[k]), bits(b[k])) << "energy, trial " << trial << " candidate " << k;
      broken += a[k] >= mp.break_energy ? 1 : 0;
    }
    // Read in place from arrays padded as energiesPadded() asks: the same bits as copied.
    std::vector<double> px(ux), py(uy);
    px.resize(EnergyModel::paddedSize(n), ux[n - 1]);
    py.resize(EnergyModel::paddedSize(n), uy[n - 1]);
    fast.energiesPadded(px.data(), py.data(), n, b.data());
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_EQ(bits(a[k]), bits(b[k])) << "padded, trial " << trial << " candidate " << k;
    fast.potentials(ux.data(), uy.data(), n, a.data());
    portable.potentials(ux.data(), uy.data(), n, b.data());
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_EQ(bits(a[k]), bits(b[k])) << "potential, trial " << trial << " candidate " << k;
    compared += n;
  }
  EXPECT_GT(broken, compared / 20);  // mates beyond lambda were among the cases
}

TEST_F(EnergyTest, PaperProfileInteractsAtEveryDistance) {
  ModelParams paper = mp;
  paper.profile = Profile::Paper;
  applyPaperProfile(paper);
  EXPECT_EQ(paper.pair_scale, 1.0);
  EXPECT_EQ(paper.obstacle_scale, 1.0);
  EXPECT_EQ(paper.obstacle_range, paper.sensing_range);
  EnergyModel em(paper);
  const Potential pphi(paper.potential);
  Neighbourhood nb = alone();
  nb.neighbours.push_back({1, 1, {0.0, 0.45}, {0.0, 0.0}});  // other group, far: still counts
  nb.neighbours.push_back({2, 0, {0.49, 0.0}, {0.5, 0.0}});  // same group leaving: no E_break
  em.prepare(nb);
  const Vec2 u{-1.0, 0.0};
  const double d1 = std::hypot(u.x * paper.dt, 0.45);
  const Vec2 p2 = Vec2{0.49, 0.0} + Vec2{0.5, 0.0} * paper.dt;
  const double d2 = std::fabs(u.x * paper.dt - p2.x);
  const double consensus = 0.5 * paper.mass * (0.5 * 0.5);  // V = sum of group mates' velocities
  const double drive = 0.5 * paper.mass * (paper.max_speed - 1.0) * (paper.max_speed - 1.0);
  EXPECT_NEAR(em.energy(u), pphi(d1, paper.charge_other) + pphi(d2, paper.charge_same) + consensus + drive, 1e-12);
}

}  // namespace
}  // namespace grf
