// Metrics (grf-model.md, "Metrics") on hand-made layouts and against a brute-force reference,
// and the run tracker's steps-to-minimum semantics.
#include "grf/metrics.hpp"
#include "support/same_bits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace {

using grf::MetricsComputer;
using grf::MetricsParams;
using grf::RobotState;
using grf::RunTracker;
using grf::SwarmMetrics;
using grf::SwarmState;
using grf::Vec2;

struct R {
  std::uint32_t group;
  double x, y;
  double vx = 0.0, vy = 0.0;
};

SwarmState makeState(const std::vector<R>& rs, std::uint64_t step = 0) {
  SwarmState s;
  s.step = step;
  for (std::uint32_t i = 0; i < rs.size(); ++i) {
    s.robots.push_back({i, rs[i].group, {rs[i].x, rs[i].y}, {rs[i].vx, rs[i].vy}});
  }
  return s;
}

SwarmMetrics computeOnce(const std::vector<R>& rs, std::uint32_t groups, MetricsParams p = {}) {
  MetricsComputer mc(p, groups);
  return mc.compute(makeState(rs));
}

using grf::test::sameBits;

TEST(MetricsTest, EmptySwarm) {
  const SwarmMetrics m = computeOnce({}, 3);
  EXPECT_EQ(m.clusters, 0);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.cohesion, 0.0);
  EXPECT_EQ(m.velocity_error, 0.0);
  EXPECT_EQ(m.group_clusters, std::vector<int>(3, 0));
  EXPECT_EQ(m.group_cohesion, std::vector<double>(3, 0.0));
  EXPECT_EQ(m.group_velocity_error, std::vector<double>(3, 0.0));
}

TEST(MetricsTest, SingleRobotsAreOneClusterEach) {
  const SwarmMetrics m = computeOnce({{0, 0.0, 0.0}, {1, 1.0, 0.0}, {2, 2.0, 0.0}, {0, 3.0, 3.0}}, 3);
  EXPECT_EQ(m.clusters, 4);
  EXPECT_EQ(m.group_clusters, (std::vector<int>{2, 1, 1}));
  EXPECT_EQ(m.group_cohesion[1], 0.0);  // a group of one robot
  EXPECT_EQ(m.group_velocity_error[2], 0.0);
  EXPECT_EQ(m.collisions, 0);
}

TEST(MetricsTest, TwoInterleavedGroups) {
  // On a line 0.1 apart, alternating groups: each group's robots are 0.2 apart (linked).
  std::vector<R> rs;
  rs.reserve(8);
  for (int i = 0; i < 8; ++i) rs.push_back({static_cast<std::uint32_t>(i % 2), 0.1 * i, 0.0});
  const SwarmMetrics m = computeOnce(rs, 2);
  EXPECT_EQ(m.clusters, 2);
  EXPECT_EQ(m.group_clusters, (std::vector<int>{1, 1}));
  EXPECT_EQ(m.collisions, 7);  // neighbours on the line, 0.1 < 0.14, any groups
}

TEST(MetricsTest, ChainOfRobotsIsOneClusterAndAGapSplitsIt) {
  std::vector<R> chain;
  chain.reserve(12);
  for (int i = 0; i < 12; ++i) chain.push_back({0, 0.29 * i, 0.5});
  EXPECT_EQ(computeOnce(chain, 1).clusters, 1);

  std::vector<R> gap;
  gap.reserve(12);
  for (int i = 0; i < 12; ++i) gap.push_back({0, 0.29 * i + (i >= 6 ? 0.31 - 0.29 : 0.0), 0.5});
  EXPECT_EQ(computeOnce(gap, 1).clusters, 2);

  // The chain in reverse id order and in a diagonal direction: still one cluster.
  std::vector<R> diag;
  for (int i = 11; i >= 0; --i) diag.push_back({0, 0.29 * i / std::sqrt(2.0), -0.29 * i / std::sqrt(2.0)});
  EXPECT_EQ(computeOnce(diag, 1).clusters, 1);
}

TEST(MetricsTest, ClusterRangeIsInclusive) {
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {0, 0.3, 0.0}}, 1).clusters, 1);
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {0, 0.30000000000000004, 0.0}}, 1).clusters, 2);
}

TEST(MetricsTest, OtherGroupsDoNotMergeClusters) {
  // Group 0 at both ends, group 1 in the middle touching both: group 0 stays split.
  const SwarmMetrics m = computeOnce({{0, 0.0, 0.0}, {1, 0.25, 0.0}, {0, 0.5, 0.0}}, 2);
  EXPECT_EQ(m.group_clusters, (std::vector<int>{2, 1}));
  EXPECT_EQ(m.clusters, 3);

  // Two groups fully overlapping: one cluster each.
  std::vector<R> rs;
  for (int i = 0; i < 10; ++i) {
    rs.push_back({0, 0.2 * i, 0.0});
    rs.push_back({1, 0.2 * i, 0.0});
  }
  const SwarmMetrics o = computeOnce(rs, 2);
  EXPECT_EQ(o.clusters, 2);
  EXPECT_EQ(o.collisions, 10);  // coincident pairs only (0.2 apart does not collide)
}

TEST(MetricsTest, CohesionAndVelocityErrorByHand) {
  // Group 0: two robots 5 apart, velocities (1,0), (0,1). Group 1: a 3-4-5 triangle,
  // velocities (0,0), (1,0), (0,2). Group 2: one robot.
  const std::vector<R> rs = {
      {0, 0.0, 0.0, 1.0, 0.0},  {0, 3.0, 4.0, 0.0, 1.0},  {1, 10.0, 0.0, 0.0, 0.0},
      {1, 13.0, 0.0, 1.0, 0.0}, {1, 10.0, 4.0, 0.0, 2.0}, {2, -8.0, -8.0, 0.5, 0.5},
  };
  const SwarmMetrics m = computeOnce(rs, 3);
  EXPECT_DOUBLE_EQ(m.group_cohesion[0], 5.0);
  EXPECT_DOUBLE_EQ(m.group_velocity_error[0], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(m.group_cohesion[1], 4.0);
  EXPECT_DOUBLE_EQ(m.group_velocity_error[1], (1.0 + 2.0 + std::sqrt(5.0)) / 3.0);
  EXPECT_EQ(m.group_cohesion[2], 0.0);
  EXPECT_EQ(m.group_velocity_error[2], 0.0);
  // Pooled over the 2 + 6 ordered pairs.
  EXPECT_DOUBLE_EQ(m.cohesion, (2 * 5.0 + 2 * 12.0) / 8.0);
  EXPECT_DOUBLE_EQ(m.velocity_error, (2 * std::sqrt(2.0) + 2 * (3.0 + std::sqrt(5.0))) / 8.0);
  EXPECT_EQ(m.clusters, 2 + 3 + 1);  // nobody is within 0.3 of a group mate
}

TEST(MetricsTest, CollisionThresholdIsTwiceTheRadius) {
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {1, 0.139, 0.0}}, 2).collisions, 1);
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {1, 0.141, 0.0}}, 2).collisions, 0);
  EXPECT_EQ(computeOnce({{0, 1.0, 1.0}, {0, 1.0, 1.139}}, 1).collisions, 1);
  EXPECT_EQ(computeOnce({{0, 1.0, 1.0}, {0, 1.0, 1.141}}, 1).collisions, 0);
  // Three robots in a tight triangle: three pairs.
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {1, 0.1, 0.0}, {2, 0.05, 0.08}}, 3).collisions, 3);
  // A larger radius is honoured (range beyond the cluster range).
  MetricsParams p;
  p.robot_radius = 0.25;
  EXPECT_EQ(computeOnce({{0, 0.0, 0.0}, {1, 0.45, 0.0}}, 2, p).collisions, 1);
}

TEST(MetricsTest, StepIsCopied) {
  MetricsComputer mc({}, 1);
  EXPECT_EQ(mc.compute(makeState({{0, 0.0, 0.0}}, 77)).step, 77u);
}

TEST(MetricsTest, GroupOutOfRangeThrows) {
  MetricsComputer mc({}, 2);
  EXPECT_THROW(mc.compute(makeState({{0, 0.0, 0.0}, {2, 1.0, 0.0}})), std::invalid_argument);
}

// ----- brute-force reference

struct Reference {
  int clusters = 0;
  int collisions = 0;
  double cohesion = 0.0, velocity_error = 0.0;
  std::vector<int> group_clusters;
  std::vector<double> group_cohesion, group_velocity_error;
};

Reference bruteForce(const SwarmState& s, const MetricsParams& p, std::uint32_t groups) {
  const auto& r = s.robots;
  const std::size_t n = r.size();
  Reference out;
  out.group_clusters.assign(groups, 0);
  out.group_cohesion.assign(groups, 0.0);
  out.group_velocity_error.assign(groups, 0.0);
  // Components by repeated flood fill over the O(N^2) graph.
  std::vector<int> comp(n, -1);
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (comp[i] >= 0) continue;
    comp[i] = next;
    ++out.group_clusters[r[i].group];
    std::vector<std::size_t> stack{i};
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < n; ++b) {
        if (comp[b] >= 0 || r[b].group != r[a].group) continue;
        const double d = std::hypot(r[b].position.x - r[a].position.x, r[b].position.y - r[a].position.y);
        if (d <= p.cluster_range) {
          comp[b] = next;
          stack.push_back(b);
        }
      }
    }
    ++next;
  }
  out.clusters = next;
  double dist = 0.0, vel = 0.0, pairs = 0.0;
  std::vector<double> gd(groups, 0.0), gv(groups, 0.0), gp(groups, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double d = std::hypot(r[j].position.x - r[i].position.x, r[j].position.y - r[i].position.y);
      if (j > i && d < 2.0 * p.robot_radius) ++out.collisions;
      if (r[i].group != r[j].group) continue;
      const double v = std::hypot(r[j].velocity.x - r[i].velocity.x, r[j].velocity.y - r[i].velocity.y);
      gd[r[i].group] += d;
      gv[r[i].group] += v;
      gp[r[i].group] += 1.0;
      dist += d;
      vel += v;
      pairs += 1.0;
    }
  }
  for (std::uint32_t g = 0; g < groups; ++g) {
    if (gp[g] > 0) {
      out.group_cohesion[g] = gd[g] / gp[g];
      out.group_velocity_error[g] = gv[g] / gp[g];
    }
  }
  if (pairs > 0) {
    out.cohesion = dist / pairs;
    out.velocity_error = vel / pairs;
  }
  return out;
}

SwarmState randomSwarm(std::mt19937_64& rng, std::uint32_t n, std::uint32_t groups, double half) {
  std::uniform_real_distribution<double> pos(-half, half), vel(-1.0, 1.0);
  SwarmState s;
  for (std::uint32_t i = 0; i < n; ++i) {
    // Contiguous blocks of ids per group, as the initial state makes them.
    const std::uint32_t g = static_cast<std::uint32_t>(static_cast<std::uint64_t>(i) * groups / n);
    s.robots.push_back({i, g, {pos(rng), pos(rng)}, {vel(rng), vel(rng)}});
  }
  return s;
}

void expectMatchesReference(const SwarmMetrics& m, const Reference& ref) {
  EXPECT_EQ(m.clusters, ref.clusters);
  EXPECT_EQ(m.collisions, ref.collisions);
  EXPECT_EQ(m.group_clusters, ref.group_clusters);
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  EXPECT_TRUE(near(m.cohesion, ref.cohesion)) << m.cohesion << " vs " << ref.cohesion;
  EXPECT_TRUE(near(m.velocity_error, ref.velocity_error)) << m.velocity_error << " vs " << ref.velocity_error;
  ASSERT_EQ(m.group_cohesion.size(), ref.group_cohesion.size());
  for (std::size_t g = 0; g < ref.group_cohesion.size(); ++g) {
    EXPECT_TRUE(near(m.group_cohesion[g], ref.group_cohesion[g])) << "group " << g;
    EXPECT_TRUE(near(m.group_velocity_error[g], ref.group_velocity_error[g])) << "group " << g;
  }
}

TEST(MetricsTest, BigRandomSwarmEqualsBruteForce) {
  std::mt19937_64 rng(31337);
  const MetricsParams p;
  MetricsComputer mc(p, 7);  // one computer reused across steps and sizes
  // Dense enough for many links, collisions and multi-robot clusters; then sparser and larger.
  const std::vector<std::pair<std::uint32_t, double>> cases = {{500, 2.5}, {300, 5.0}, {800, 4.0}, {7, 1.0}};
  for (const auto& [n, half] : cases) {
    const SwarmState s = randomSwarm(rng, n, 7, half);
    const Reference ref = bruteForce(s, p, 7);
    expectMatchesReference(mc.compute(s), ref);
    EXPECT_GE(ref.clusters, 7);
  }
}

TEST(MetricsTest, OtherRangesEqualBruteForce) {
  std::mt19937_64 rng(4);
  const std::vector<std::pair<double, double>> cases = {{0.5, 0.07}, {0.1, 0.2}, {1.3, 0.0}};
  for (const auto& [range, radius] : cases) {
    MetricsParams p;
    p.cluster_range = range;
    p.robot_radius = radius;
    MetricsComputer mc(p, 3);
    const SwarmState s = randomSwarm(rng, 400, 3, 3.0);
    expectMatchesReference(mc.compute(s), bruteForce(s, p, 3));
  }
}

TEST(MetricsTest, ResultDoesNotDependOnTheOrderOfTheStates) {
  std::mt19937_64 rng(8);
  const SwarmState s = randomSwarm(rng, 300, 5, 3.0);
  SwarmState shuffled = s;
  std::shuffle(shuffled.robots.begin(), shuffled.robots.end(), rng);
  MetricsComputer a({}, 5), b({}, 5);
  const SwarmMetrics ma = a.compute(s), mb = b.compute(shuffled);
  EXPECT_EQ(ma.clusters, mb.clusters);
  EXPECT_EQ(ma.collisions, mb.collisions);
  EXPECT_EQ(ma.group_clusters, mb.group_clusters);
  EXPECT_TRUE(sameBits(ma.cohesion, mb.cohesion));
  EXPECT_TRUE(sameBits(ma.velocity_error, mb.velocity_error));
  for (std::size_t g = 0; g < 5; ++g) {
    EXPECT_TRUE(sameBits(ma.group_cohesion[g], mb.group_cohesion[g]));
    EXPECT_TRUE(sameBits(ma.group_velocity_error[g], mb.group_velocity_error[g]));
  }
}

TEST(MetricsTest, RepeatedComputeIsIdenticalAndIntoOutReusesIt) {
  std::mt19937_64 rng(9);
  const SwarmState s = randomSwarm(rng, 200, 4, 2.0);
  MetricsComputer mc({}, 4);
  const SwarmMetrics first = mc.compute(s);
  SwarmMetrics out;
  for (int k = 0; k < 3; ++k) {
    mc.compute(s, out);
    EXPECT_EQ(out.clusters, first.clusters);
    EXPECT_EQ(out.collisions, first.collisions);
    EXPECT_TRUE(sameBits(out.cohesion, first.cohesion));
    EXPECT_EQ(out.group_clusters, first.group_clusters);
    EXPECT_EQ(out.group_cohesion, first.group_cohesion);
  }
}

// The parts Simulation hands to its threads: the cluster pass and the groups' pairs, taken
// here by two threads in a scrambled order (the cluster pass last), give compute()'s bits.
TEST(MetricsTest, PartsFromTwoThreadsInAnyOrderEqualCompute) {
  std::mt19937_64 rng(12);
  const std::uint32_t groups = 9;
  for (const std::uint32_t n : {400u, 61u, 3u}) {
    const SwarmState s = randomSwarm(rng, n, groups, 2.5);
    MetricsComputer whole({}, groups), parts({}, groups);
    const SwarmMetrics expected = whole.compute(s);
    SwarmMetrics out;
    out.cohesion = 99.0;  // begin() resets what a previous step left
    out.group_cohesion.assign(2, 7.0);
    parts.begin(s, out);
    std::vector<std::uint32_t> order(groups);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), rng);
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      MetricsComputer::PairScratch scratch;
      for (std::size_t t; (t = next.fetch_add(1)) <= order.size();) {
        if (t == order.size()) {
          parts.clusterPass(s, out);
        } else {
          parts.groupPairs(s, order[t], out, scratch);
        }
      }
    };
    std::thread other(worker);
    worker();
    other.join();
    parts.end(out);
    EXPECT_EQ(out.step, expected.step);
    EXPECT_EQ(out.clusters, expected.clusters);
    EXPECT_EQ(out.collisions, expected.collisions);
    EXPECT_EQ(out.group_clusters, expected.group_clusters);
    EXPECT_TRUE(sameBits(out.cohesion, expected.cohesion)) << n;
    EXPECT_TRUE(sameBits(out.velocity_error, expected.velocity_error)) << n;
    ASSERT_EQ(out.group_cohesion.size(), groups);
    for (std::uint32_t g = 0; g < groups; ++g) {
      EXPECT_TRUE(sameBits(out.group_cohesion[g], expected.group_cohesion[g])) << n << " group " << g;
      EXPECT_TRUE(sameBits(out.group_velocity_error[g], expected.group_velocity_error[g])) << n << " group " << g;
    }
  }
}

// ----- RunTracker

SwarmMetrics at(std::uint64_t step, int clusters) {
  SwarmMetrics m;
  m.step = step;
  m.clusters = clusters;
  return m;
}

TEST(RunTrackerTest, NothingAddedYet) {
  RunTracker t(3);
  EXPECT_EQ(t.minClusters(), -1);
  EXPECT_FALSE(t.firstStepAtMin().has_value());
  EXPECT_FALSE(t.firstStepAtGroups().has_value());
  EXPECT_FALSE(t.reachedGroups());
}

TEST(RunTrackerTest, MinimumMovesToWhereANewMinimumIsFirstReached) {
  RunTracker t(3);
  t.add(at(0, 10));
  EXPECT_EQ(t.minClusters(), 10);
  EXPECT_EQ(t.firstStepAtMin(), 0u);
  t.add(at(1, 7));
  t.add(at(2, 7));  // equal again: first step stays 1
  t.add(at(3, 9));
  EXPECT_EQ(t.minClusters(), 7);
  EXPECT_EQ(t.firstStepAtMin(), 1u);
  EXPECT_FALSE(t.reachedGroups());
  t.add(at(4, 5));
  EXPECT_EQ(t.minClusters(), 5);
  EXPECT_EQ(t.firstStepAtMin(), 4u);
  t.add(at(7, 3));
  t.add(at(8, 4));
  t.add(at(9, 3));
  EXPECT_EQ(t.minClusters(), 3);
  EXPECT_EQ(t.firstStepAtMin(), 7u);
  EXPECT_TRUE(t.reachedGroups());
  EXPECT_EQ(t.firstStepAtGroups(), 7u);
}

TEST(RunTrackerTest, GroupsReachedThenLeftKeepsTheFirstStep) {
  RunTracker t(2);
  t.add(at(5, 4));
  t.add(at(6, 2));
  t.add(at(7, 3));
  t.add(at(8, 2));
  EXPECT_EQ(t.firstStepAtGroups(), 6u);
  EXPECT_EQ(t.firstStepAtMin(), 6u);
}

TEST(RunTrackerTest, NeverReachingTheGroupsLeavesItEmpty) {
  RunTracker t(5);
  for (std::uint64_t s = 0; s < 100; ++s) t.add(at(s, 20 - static_cast<int>(s / 10)));
  EXPECT_EQ(t.minClusters(), 11);
  EXPECT_EQ(t.firstStepAtMin(), 90u);
  EXPECT_FALSE(t.firstStepAtGroups().has_value());
  EXPECT_FALSE(t.reachedGroups());
}

}  // namespace
