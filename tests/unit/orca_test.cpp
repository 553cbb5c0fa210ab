// ORCA (grf/orca.hpp): the half-planes of crafted pairs by hand, pairs that must keep apart, a
// robot boxed in (LP3), and the linear program against a brute-force search.
#include "grf/orca.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "grf/random.hpp"

namespace grf {
namespace {

double norm(Vec2 a) { return std::hypot(a.x, a.y); }
double violation(const OrcaLine& l, Vec2 x) {
  const Vec2 d = l.point - x;
  return l.direction.x * d.y - l.direction.y * d.x;
}
double worstViolation(const std::vector<OrcaLine>& lines, Vec2 x) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const OrcaLine& l : lines) worst = std::max(worst, violation(l, x));
  return worst;
}

const OrcaSolverParams kPso;  // combined radius 0.18, tau 3, dt 0.02, max speed 1

// baselines.md §3.3: two robots at rest 1 m apart, each preferring to drive at the other.
TEST(Orca, TwoRobotsHeadOnAtRestUseTheCutOffCircle) {
  const OrcaLine a = orcaLine({0.0, 0.0}, {{1.0, 0.0}, {0.0, 0.0}}, kPso);
  EXPECT_NEAR(a.point.x, 0.136667, 1e-6);
  EXPECT_NEAR(a.point.y, 0.0, 1e-12);
  EXPECT_NEAR(a.direction.x, 0.0, 1e-12);
  EXPECT_NEAR(a.direction.y, 1.0, 1e-12);
  const OrcaLine b = orcaLine({0.0, 0.0}, {{-1.0, 0.0}, {0.0, 0.0}}, kPso);
  EXPECT_NEAR(b.point.x, -0.136667, 1e-6);
  EXPECT_NEAR(b.direction.y, -1.0, 1e-12);

  OrcaScratch scratch;
  const OrcaNeighbour to_b{{1.0, 0.0}, {0.0, 0.0}}, to_a{{-1.0, 0.0}, {0.0, 0.0}};
  const OrcaResult va = orcaVelocity({0.0, 0.0}, {1.0, 0.0}, {&to_b, 1}, kPso, scratch);
  const OrcaResult vb = orcaVelocity({0.0, 0.0}, {-1.0, 0.0}, {&to_a, 1}, kPso, scratch);
  EXPECT_TRUE(va.feasible);
  EXPECT_NEAR(va.velocity.x, 0.136667, 1e-6);
  EXPECT_NEAR(va.velocity.y, 0.0, 1e-12);
  EXPECT_NEAR(vb.velocity.x, -0.136667, 1e-6);
  // One step of explicit Euler: the positions of §3.3.
  EXPECT_NEAR(0.0 + va.velocity.x * kPso.dt, 0.0027333, 1e-7);
  EXPECT_NEAR(1.0 + vb.velocity.x * kPso.dt, 0.9972667, 1e-7);
}

TEST(Orca, LegsAndOverlapGiveUnitDirectionsThroughTheHalfChange) {
  // Passing by: relative velocity along the cone's left or right leg.
  const OrcaLine left = orcaLine({0.5, 0.3}, {{1.0, 0.2}, {-0.5, -0.3}}, kPso);
  EXPECT_NEAR(norm(left.direction), 1.0, 1e-12);
  const OrcaLine right = orcaLine({0.5, -0.3}, {{1.0, 0.2}, {-0.5, 0.3}}, kPso);
  EXPECT_NEAR(norm(right.direction), 1.0, 1e-12);
  // Overlapping (0.1 m < 0.18 m) at rest: the line pushes the robot away at (r/dt - |P|/dt)/2.
  const OrcaLine overlap = orcaLine({0.0, 0.0}, {{0.1, 0.0}, {0.0, 0.0}}, kPso);
  EXPECT_NEAR(overlap.point.x, -(0.18 - 0.1) / kPso.dt / 2.0, 1e-9);
  EXPECT_NEAR(overlap.direction.y, 1.0, 1e-12);
  EXPECT_GT(violation(overlap, {0.0, 0.0}), 0.0) << "standing still keeps the overlap";
  // Coincident robots with the same velocity: a finite line all the same.
  const OrcaLine same = orcaLine({0.2, 0.0}, {{0.0, 0.0}, {0.0, 0.0}}, kPso);
  EXPECT_TRUE(std::isfinite(same.point.x) && std::isfinite(same.direction.x));
}

TEST(Orca, WithoutNeighboursThePreferredVelocityIsClippedToTheDisc) {
  OrcaScratch scratch;
  const OrcaResult fast = orcaVelocity({0.0, 0.0}, {2.0, 1.0}, {}, kPso, scratch);
  EXPECT_NEAR(fast.velocity.x, 2.0 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(fast.velocity.y, 1.0 / std::sqrt(5.0), 1e-12);
  const OrcaResult slow = orcaVelocity({0.9, 0.0}, {0.3, -0.4}, {}, kPso, scratch);
  EXPECT_EQ(slow.velocity.x, 0.3);
  EXPECT_EQ(slow.velocity.y, -0.4);
  EXPECT_TRUE(slow.feasible);
}

TEST(Orca, ParallelHalfPlanesBoundASlabOrLeaveNothing) {
  // x >= 0.2 and x <= 0.5: a slab, the preferred (1, 0.3) goes to its edge.
  std::vector<OrcaLine> lines = {{{0.2, 0.0}, {0.0, -1.0}}, {{0.5, 0.0}, {0.0, 1.0}}};
  Vec2 x;
  EXPECT_EQ(orcaLinearProgram2(lines, 1.0, {1.0, 0.3}, false, x), 2u);
  EXPECT_NEAR(x.x, 0.5, 1e-12);
  EXPECT_NEAR(x.y, 0.3, 1e-12);
  // And x >= 0.7: nothing is left, LP2 stops at that line; LP3 halves the violation.
  lines.push_back({{0.7, 0.0}, {0.0, -1.0}});
  const std::size_t met = orcaLinearProgram2(lines, 1.0, {1.0, 0.3}, false, x);
  EXPECT_EQ(met, 2u);
  std::vector<OrcaLine> projected;
  orcaLinearProgram3(lines, met, 1.0, x, projected);
  EXPECT_NEAR(x.x, 0.6, 1e-9);
  EXPECT_NEAR(worstViolation(lines, x), 0.1, 1e-9);
}

// Two robots driven towards goals across each other's path, each taking its ORCA velocity from
// the start-of-step state (synchronous), explicit Euler.
struct PairRun {
  double min_distance = std::numeric_limits<double>::infinity();
  double max_speed = 0.0;
  Vec2 a, b;
};
PairRun runPair(Vec2 a, Vec2 goal_a, Vec2 b, Vec2 goal_b, int steps) {
  PairRun run;
  Vec2 va, vb;
  OrcaScratch scratch;
  auto towards = [](Vec2 from, Vec2 to) {
    const Vec2 d = to - from;
    const double n = norm(d);
    return n > 1.0 ? d * (1.0 / n) : d;
  };
  for (int t = 0; t < steps; ++t) {
    const OrcaNeighbour of_b{b - a, vb - va}, of_a{a - b, va - vb};
    const Vec2 na = orcaVelocity(va, towards(a, goal_a), {&of_b, 1}, kPso, scratch).velocity;
    const Vec2 nb = orcaVelocity(vb, towards(b, goal_b), {&of_a, 1}, kPso, scratch).velocity;
    va = na;
    vb = nb;
    a = a + va * kPso.dt;
    b = b + vb * kPso.dt;
    run.min_distance = std::min(run.min_distance, norm(a - b));
    run.max_speed = std::max({run.max_speed, norm(va), norm(vb)});
  }
  run.a = a;
  run.b = b;
  return run;
}

TEST(Orca, AHeadOnPairPassesWithoutTouching) {
  // Slightly off the axis, so that the symmetric stand-off is broken and they pass.
  const PairRun run = runPair({-2.0, 0.02}, {2.0, 0.02}, {2.0, -0.02}, {-2.0, -0.02}, 1000);
  EXPECT_GE(run.min_distance, kPso.combined_radius - 1e-9);
  EXPECT_LE(run.max_speed, kPso.max_speed + 1e-12);
  EXPECT_NEAR(run.a.x, 2.0, 0.05) << "both reach their goals";
  EXPECT_NEAR(run.b.x, -2.0, 0.05);
}

TEST(Orca, AnExactlyHeadOnPairNeverTouches) {
  const PairRun run = runPair({-2.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {-2.0, 0.0}, 1000);
  EXPECT_GE(run.min_distance, kPso.combined_radius - 1e-9);
  EXPECT_LE(run.max_speed, kPso.max_speed + 1e-12);
}

TEST(Orca, ACrossingPairPassesWithoutTouching) {
  // Both would reach the origin within 0.1 s of each other. (Exactly together, the pair is
  // mirror-symmetric about the diagonal and ORCA's symmetric stand-off holds them there.)
  const PairRun run = runPair({-2.0, 0.0}, {2.0, 0.0}, {0.0, -2.1}, {0.0, 2.0}, 1000);
  EXPECT_GE(run.min_distance, kPso.combined_radius - 1e-9);
  EXPECT_LE(run.max_speed, kPso.max_speed + 1e-12);
  EXPECT_NEAR(run.a.x, 2.0, 0.05);
  EXPECT_NEAR(run.b.y, 2.0, 0.05);
}

// Velocities of the disc on a polar grid fine enough for the tolerances below.
std::vector<Vec2> discSamples(double radius) {
  std::vector<Vec2> out{{0.0, 0.0}};
  const int rings = 400, spokes = 1440;
  for (int r = 1; r <= rings; ++r) {
    for (int k = 0; k < spokes; ++k) {
      const double rho = radius * r / rings, phi = 2.0 * M_PI * k / spokes;
      out.push_back({rho * std::cos(phi), rho * std::sin(phi)});
    }
  }
  return out;
}

TEST(Orca, ABoxedInRobotGetsTheLeastViolatingVelocity) {
  // Neighbours overlapping the robot on four sides (and a fifth) and driving into it: no
  // velocity meets every half-plane, LP3 minimises the worst violation.
  std::vector<OrcaNeighbour> around = {{{0.15, 0.0}, {-1.0, 0.0}},
                                       {{-0.12, 0.02}, {1.0, 0.0}},
                                       {{0.01, 0.16}, {0.0, -0.8}},
                                       {{0.0, -0.14}, {0.1, 0.9}},
                                       {{0.11, 0.11}, {-0.5, -0.5}}};
  OrcaScratch scratch;
  const OrcaResult r = orcaVelocity({0.1, -0.2}, {0.7, 0.1}, around, kPso, scratch);
  EXPECT_FALSE(r.feasible);
  ASSERT_TRUE(std::isfinite(r.velocity.x) && std::isfinite(r.velocity.y));
  EXPECT_LE(norm(r.velocity), kPso.max_speed + 1e-9);
  std::vector<OrcaLine> lines;
  for (const auto& n : around) lines.push_back(orcaLine({0.1, -0.2}, n, kPso));
  double best = std::numeric_limits<double>::infinity();
  for (Vec2 x : discSamples(kPso.max_speed)) best = std::min(best, worstViolation(lines, x));
  EXPECT_GT(best, 0.0) << "infeasible indeed";
  EXPECT_LE(worstViolation(lines, r.velocity), best + 1e-9) << "no sampled velocity violates less";
  EXPECT_GE(worstViolation(lines, r.velocity), best - 5e-3) << "and the samples come close to it";
}

TEST(Orca, LinearProgramMatchesABruteForceSearch) {
  // Random robots with up to six neighbours apart from it: whenever LP2 succeeds, its answer
  // meets every half-plane and no sampled feasible velocity is nearer the preferred one;
  // whenever it fails, no sampled velocity is feasible.
  const std::vector<Vec2> samples = discSamples(kPso.max_speed);
  int feasible_cases = 0, infeasible_cases = 0;
  OrcaScratch scratch;
  for (std::uint64_t c = 0; c < 60; ++c) {
    RandomStream rs(7, c, 0, Purpose::InitialState);
    const Vec2 own{rs.uniform(-0.7, 0.7), rs.uniform(-0.7, 0.7)};
    const Vec2 pref{rs.uniform(-1.2, 1.2), rs.uniform(-1.2, 1.2)};
    std::vector<OrcaNeighbour> nbs(1 + c % 6);
    for (auto& n : nbs) {
      do {
        n.rel_position = {rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0)};
      } while (norm(n.rel_position) <= kPso.combined_radius + 0.02);
      n.rel_velocity = Vec2{rs.uniform(-0.7, 0.7), rs.uniform(-0.7, 0.7)} - own;
    }
    std::vector<OrcaLine> lines;
    for (const auto& n : nbs) lines.push_back(orcaLine(own, n, kPso));
    const OrcaResult r = orcaVelocity(own, pref, nbs, kPso, scratch);
    ASSERT_LE(norm(r.velocity), kPso.max_speed + 1e-9) << "case " << c;
    if (r.feasible) {
      ++feasible_cases;
      EXPECT_LE(worstViolation(lines, r.velocity), 1e-9) << "case " << c;
      const double got = norm(r.velocity - pref);
      for (Vec2 x : samples) {
        if (worstViolation(lines, x) <= 0.0) {
          ASSERT_GE(norm(x - pref), got - 1e-9) << "case " << c;
        }
      }
    } else {
      ++infeasible_cases;
      for (Vec2 x : samples) ASSERT_GT(worstViolation(lines, x), 0.0) << "case " << c;
    }
  }
  EXPECT_GT(feasible_cases, 40);
}

TEST(Orca, ScratchIsReusedWithoutGrowing) {
  OrcaScratch scratch;
  const std::vector<OrcaNeighbour> nbs = {{{0.5, 0.0}, {-0.5, 0.0}}, {{0.0, 0.6}, {0.0, -0.4}}};
  orcaVelocity({0.0, 0.0}, {1.0, 1.0}, nbs, kPso, scratch);
  const OrcaLine* storage = scratch.lines.data();
  const Vec2 v1 = orcaVelocity({0.0, 0.0}, {1.0, 1.0}, nbs, kPso, scratch).velocity;
  EXPECT_EQ(scratch.lines.data(), storage) << "no reallocation on a second call";
  const Vec2 v2 = orcaVelocity({0.0, 0.0}, {1.0, 1.0}, nbs, kPso, scratch).velocity;
  EXPECT_EQ(v1.x, v2.x);
  EXPECT_EQ(v1.y, v2.y);
}

}  // namespace
}  // namespace grf
