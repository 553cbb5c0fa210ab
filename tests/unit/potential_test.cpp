// Phi against the check values of grf-model.md, and both speed limits on edge cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grf/params.hpp"
#include "grf/potential.hpp"

namespace grf {
namespace {

struct CheckRow {
  double d, same, other, wall;
};

// grf-model.md, "Check values (reference profile)".
constexpr CheckRow kRows[] = {
    {0.15, 436.963, 967.479, 12207.47}, {0.20, -74.048, 323.839, 2415.348}, {0.26, -127.233, 178.834, 679.225},
    {0.30, -121.747, 143.512, 396.213}, {0.50, -79.131, 80.024, 135.824},
};

TEST(Potential, MatchesCheckValues) {
  const ModelParams m;
  const Potential phi(m.potential);
  for (const CheckRow& r : kRows) {
    SCOPED_TRACE(r.d);
    EXPECT_NEAR(phi(m.pair_scale * r.d, m.charge_same), r.same, 6e-4);  // given to 3 decimals
    EXPECT_NEAR(phi(m.pair_scale * r.d, m.charge_other), r.other, 6e-4);
    EXPECT_NEAR(phi(m.obstacle_scale * r.d, m.charge_obstacle), r.wall, 6e-3);  // 2 to 3 decimals
  }
}

TEST(Potential, SameGroupWellNear026) {
  const ModelParams m;
  const Potential phi(m.potential);
  double best_d = 0, best = std::numeric_limits<double>::infinity();
  for (double d = 0.1; d < 0.5; d += 0.001) {
    const double e = phi(m.pair_scale * d, m.charge_same);
    if (e < best) best = e, best_d = d;
  }
  EXPECT_NEAR(best_d, 0.26, 0.02);
  EXPECT_LT(best, 0.0);
}

TEST(Potential, FiniteAtZero) {
  const Potential phi(PotentialParams{});
  EXPECT_TRUE(std::isfinite(phi(0.0, -16.0)));
  EXPECT_TRUE(std::isfinite(phi(0.0, 16.0)));
}

TEST(SpeedLimit, BoxKeepsDirectionAndAllowsDiagonal) {
  const Vec2 u = limitSpeed({3.0, 1.5}, 1.0, SpeedLimit::Box);
  EXPECT_DOUBLE_EQ(u.x, 1.0);
  EXPECT_DOUBLE_EQ(u.y, 0.5);
  const Vec2 diag = limitSpeed({2.0, 2.0}, 1.0, SpeedLimit::Box);
  EXPECT_DOUBLE_EQ(std::hypot(diag.x, diag.y), std::sqrt(2.0));
  const Vec2 inside = limitSpeed({0.3, -0.9}, 1.0, SpeedLimit::Box);
  EXPECT_EQ(inside.x, 0.3);
  EXPECT_EQ(inside.y, -0.9);
}

TEST(SpeedLimit, ZeroComponents) {
  for (SpeedLimit kind : {SpeedLimit::Box, SpeedLimit::Euclidean}) {
    const Vec2 a = limitSpeed({0.0, 5.0}, 1.0, kind);
    EXPECT_EQ(a.x, 0.0);
    EXPECT_DOUBLE_EQ(a.y, 1.0);
    const Vec2 b = limitSpeed({-7.0, 0.0}, 1.0, kind);
    EXPECT_DOUBLE_EQ(b.x, -1.0);
    EXPECT_EQ(b.y, 0.0);
    const Vec2 z = limitSpeed({0.0, 0.0}, 1.0, kind);
    EXPECT_EQ(z.x, 0.0);
    EXPECT_EQ(z.y, 0.0);
  }
}

TEST(SpeedLimit, EuclideanLimitsNorm) {
  const Vec2 u = limitSpeed({3.0, 4.0}, 1.0, SpeedLimit::Euclidean);
  EXPECT_NEAR(u.x, 0.6, 1e-15);
  EXPECT_NEAR(u.y, 0.8, 1e-15);
  EXPECT_LE(std::hypot(u.x, u.y), 1.0 + 1e-15);
}

TEST(SpeedLimit, HugeAndNonFiniteNeverNaN) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double big = std::numeric_limits<double>::max();
  for (SpeedLimit kind : {SpeedLimit::Box, SpeedLimit::Euclidean}) {
    SCOPED_TRACE(kind == SpeedLimit::Box ? "box" : "euclidean");
    for (Vec2 in : {Vec2{big, big}, Vec2{-big, 1.0}, Vec2{inf, 0.0}, Vec2{-inf, inf}, Vec2{nan, 0.5}, Vec2{nan, nan},
                    Vec2{inf, nan}, Vec2{1e-300, -1e-300}, Vec2{big, -inf}}) {
      const Vec2 u = limitSpeed(in, 1.0, kind);
      ASSERT_TRUE(std::isfinite(u.x) && std::isfinite(u.y)) << in.x << "," << in.y;
      EXPECT_LE(std::max(std::fabs(u.x), std::fabs(u.y)), 1.0);
    }
    const Vec2 a = limitSpeed({inf, 3.0}, 1.0, kind);
    EXPECT_EQ(a.x, 1.0);
    EXPECT_EQ(a.y, 0.0);
    const Vec2 b = limitSpeed({nan, 0.5}, 1.0, kind);
    EXPECT_EQ(b.x, 0.0);
    EXPECT_EQ(b.y, 0.5);
    const Vec2 c = limitSpeed({-big, big}, 1.0, kind);
    EXPECT_LT(c.x, 0.0);
    EXPECT_GT(c.y, 0.0);
    EXPECT_DOUBLE_EQ(-c.x, c.y);
  }
}

}  // namespace
}  // namespace grf
