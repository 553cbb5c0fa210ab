// Sensing emulation: the range-limited neighbourhood, canonical order, noise statistics and
// both noise modes, and sensed obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "grf/obstacles.hpp"
#include "grf/sensing.hpp"

namespace grf {
namespace {

SwarmState line(std::initializer_list<double> xs) {
  SwarmState s;
  s.step = 5;
  std::uint32_t id = 0;
  for (double x : xs) {
    s.robots.push_back({id, id % 2, {x, 0.0}, {0.1 * id, -0.2}});
    ++id;
  }
  return s;
}

TEST(Sensing, RangeLimitedSortedAndRelative) {
  const ModelParams mp;
  SensingModel sm(mp, {}, {}, 1);
  const SwarmState s = line({0.0, 0.49, -0.3, 0.51, 0.2, -0.5});
  sm.update(s);
  Neighbourhood nb;
  sm.sense(0, nb);
  EXPECT_EQ(nb.self_id, 0u);
  EXPECT_EQ(nb.self_group, 0u);
  EXPECT_EQ(nb.step, 5u);
  EXPECT_EQ(nb.own_velocity.x, 0.0);
  ASSERT_EQ(nb.neighbours.size(), 4u);  // 0.51 is out of range, 0.5 exactly is in
  const std::uint32_t ids[] = {1, 2, 4, 5};
  for (std::size_t k = 0; k < 4; ++k) {
    const Neighbour& n = nb.neighbours[k];
    EXPECT_EQ(n.id, ids[k]);
    EXPECT_EQ(n.group, ids[k] % 2);
    EXPECT_EQ(n.rel_position.x, s.robots[ids[k]].position.x);
    EXPECT_EQ(n.rel_velocity.x, 0.1 * ids[k]);
    EXPECT_EQ(n.rel_velocity.y, 0.0);
  }
}

// Every robot's neighbours, against all pairs: the robots within range, by increasing index,
// whether the indices near a robot are few and close (a group's robots gathered, indices in a
// row, spanning one or several 64-bit words) or spread over the swarm (robots scattered).
TEST(Sensing, NeighboursAreThoseInRangeByIncreasingIndex) {
  const ModelParams mp;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto check = [&](const SwarmState& s) {
    SensingModel sm(mp, {}, {}, 1);
    sm.update(s);
    Neighbourhood nb;
    for (std::uint32_t i = 0; i < s.robots.size(); ++i) {
      sm.sense(i, nb);
      std::vector<std::uint32_t> want, got;
      for (std::uint32_t j = 0; j < s.robots.size(); ++j) {
        const Vec2 d = s.robots[j].position - s.robots[i].position;
        if (j != i && d.x * d.x + d.y * d.y <= mp.sensing_range * mp.sensing_range) want.push_back(j);
      }
      for (const Neighbour& n : nb.neighbours) got.push_back(n.id);
      ASSERT_EQ(got, want) << "robot " << i << " of " << s.robots.size();
    }
  };
  for (const std::uint32_t group : {10u, 64u, 150u}) {
    // Groups gathered: robot i in a disc around its group's centre.
    SwarmState gathered;
    for (std::uint32_t i = 0; i < 4 * group; ++i) {
      const double cx = 2.0 * static_cast<double>(i / group), r = 0.4 * unit(rng), a = 6.283185307179586 * unit(rng);
      gathered.robots.push_back({i, i / group, {cx + r * std::cos(a), r * std::sin(a)}, {}});
    }
    check(gathered);
  }
  SwarmState scattered;
  for (std::uint32_t i = 0; i < 3000; ++i)
    scattered.robots.push_back({i, i % 7, {20.0 * unit(rng), 20.0 * unit(rng)}, {}});
  check(scattered);
}

TEST(Sensing, PerObservationNoiseHasTheSpecifiedSigma) {
  ModelParams mp;
  NoiseParams noise{0.06, NoiseMode::PerObservation};
  SensingModel sm(mp, noise, {}, 3);
  EXPECT_DOUBLE_EQ(sm.positionSigma(), 0.06 * 0.5 / 3);
  EXPECT_DOUBLE_EQ(sm.velocitySigma(), 0.06 * 1.0 / 3);
  SwarmState s = line({0.0, 0.1});
  double sum2p = 0, sum2v = 0;
  const int steps = 4000;
  Neighbourhood a, b;
  for (int t = 0; t < steps; ++t) {
    s.step = t;
    sm.update(s);
    sm.sense(0, a);
    sm.sense(1, b);
    ASSERT_EQ(a.neighbours.size(), 1u);
    const double ep = a.neighbours[0].rel_position.x - 0.1;
    const double ev = a.neighbours[0].rel_velocity.x - 0.1;
    sum2p += ep * ep;
    sum2v += ev * ev;
    // Observations are independent: robot 1's view of 0 is not the mirror of 0's view of 1.
    ASSERT_NE(a.neighbours[0].rel_position.x, -b.neighbours[0].rel_position.x);
  }
  EXPECT_NEAR(std::sqrt(sum2p / steps), sm.positionSigma(), 0.05 * sm.positionSigma());
  EXPECT_NEAR(std::sqrt(sum2v / steps), sm.velocitySigma(), 0.05 * sm.velocitySigma());
}

TEST(Sensing, PerRobotNoiseIsSharedByObservers) {
  ModelParams mp;
  SensingModel sm(mp, {0.1, NoiseMode::PerRobot}, {}, 3);
  const SwarmState s = line({0.0, 0.1, 0.2});
  sm.update(s);
  Neighbourhood a, b;
  sm.sense(0, a);
  sm.sense(1, b);
  // Both see robot 2 at the same noisy absolute position.
  const Vec2 seen_by_0 = a.neighbours.back().rel_position + s.robots[0].position;
  const Vec2 seen_by_1 = b.neighbours.back().rel_position + s.robots[1].position;
  ASSERT_EQ(a.neighbours.back().id, 2u);
  EXPECT_NEAR(seen_by_0.x, seen_by_1.x, 1e-15);
  EXPECT_NE(seen_by_0.x, 0.2);
}

TEST(Sensing, NeighbourSetDecidedFromNoisyPositions) {
  // A robot right at the edge of range is seen at some steps and not at others.
  ModelParams mp;
  SensingModel sm(mp, {0.1, NoiseMode::PerObservation}, {}, 8);
  SwarmState s = line({0.0, 0.5});
  int seen = 0;
  Neighbourhood nb;
  for (int t = 0; t < 400; ++t) {
    s.step = t;
    sm.update(s);
    sm.sense(0, nb);
    seen += static_cast<int>(nb.neighbours.size());
    for (const Neighbour& n : nb.neighbours) EXPECT_LE(std::hypot(n.rel_position.x, n.rel_position.y), 0.5);
  }
  EXPECT_GT(seen, 100);
  EXPECT_LT(seen, 300);
}

TEST(Sensing, ReportsOnlyNearbyObstaclesRelative) {
  ModelParams mp;
  SensingModel sm(mp, {}, {arenaWalls(5.0), {}}, 1);
  SwarmState s = line({0.0, 4.8});
  sm.update(s);
  Neighbourhood nb;
  sm.sense(0, nb);
  EXPECT_TRUE(nb.obstacles.empty());
  sm.sense(1, nb);
  ASSERT_EQ(nb.obstacles.segments.size(), 1u);
  EXPECT_NEAR(nb.obstacles.segments[0].a.x, 0.2, 1e-12);
}

}  // namespace
}  // namespace grf
