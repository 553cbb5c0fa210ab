// Obstacle points: wall chords at a wall and at a corner, clipped segments, circle arcs,
// and what a robot senses of the arena.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grf/obstacles.hpp"

namespace grf {
namespace {

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

ObstacleSet walls(double w) { return {arenaWalls(w), {}}; }

TEST(Obstacles, NoPointsAwayFromWalls) {
  std::vector<Vec2> pts;
  sampleObstaclePoints(walls(5.0), {4.69, 0.0}, 0.3, 0.1, pts);
  EXPECT_TRUE(pts.empty());
}

TEST(Obstacles, ChordAtOneWall) {
  std::vector<Vec2> pts;
  const Vec2 p{4.9, 1.0};
  sampleObstaclePoints(walls(5.0), p, 0.3, 0.1, pts);
  // Line x = 5 at distance 0.1: chord y in 1 +- sqrt(0.09 - 0.01) = 1 +- 0.28284.
  const double half = std::sqrt(0.08);
  ASSERT_EQ(pts.size(), 7u);  // 2 end points + 5 inside (0.1 apart from the lower end)
  EXPECT_DOUBLE_EQ(pts[0].x, 5.0);
  EXPECT_NEAR(pts[0].y, 1.0 - half, 1e-12);
  EXPECT_NEAR(pts[1].y, 1.0 + half, 1e-12);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(pts[2 + k].y, 1.0 - half + 0.1 * (k + 1), 1e-12);
  for (const Vec2& o : pts) {
    EXPECT_DOUBLE_EQ(o.x, 5.0);
    EXPECT_LE(dist(o, p), 0.3 + 1e-12);
  }
}

TEST(Obstacles, CornerSeesBothWallLines) {
  std::vector<Vec2> pts;
  const Vec2 p{4.9, 4.9};
  sampleObstaclePoints(walls(5.0), p, 0.3, 0.1, pts);
  int on_right = 0, on_top = 0, beyond = 0;
  for (const Vec2& o : pts) {
    EXPECT_LE(dist(o, p), 0.3 + 1e-12);
    if (o.x == 5.0) ++on_right;
    if (o.y == 5.0) ++on_top;
    if (o.x > 5.0 || o.y > 5.0) ++beyond;
  }
  EXPECT_EQ(on_right, 7);
  EXPECT_EQ(on_top, 7);
  EXPECT_EQ(pts.size(), 14u);
  // Wall lines are infinite, as in the reference model: chords extend past the corner.
  EXPECT_EQ(beyond, 6);  // per wall: the far end and the last two inner points
}

TEST(Obstacles, SegmentChordIsClipped) {
  std::vector<Vec2> pts;
  const ObstacleSet set{polygonEdges({{0, 0}, {1, 0}, {1, -1}}), {}};
  sampleObstaclePoints(set, {0.0, 0.1}, 0.3, 0.1, pts);
  // Edge (0,0)-(1,0): chord x in [-0.283, 0.283] clipped to [0, 0.283].
  // Edge (-1 side) (1,-1)-(0,0) passes through the origin too: its chord starts at the origin.
  ASSERT_GE(pts.size(), 4u);
  EXPECT_EQ(pts[0].x, 0.0);
  EXPECT_EQ(pts[0].y, 0.0);
  EXPECT_NEAR(pts[1].x, std::sqrt(0.08), 1e-12);
  EXPECT_NEAR(pts[2].x, 0.1, 1e-12);
  EXPECT_NEAR(pts[3].x, 0.2, 1e-12);
  for (const Vec2& o : pts) EXPECT_LE(dist(o, {0.0, 0.1}), 0.3 + 1e-12);
}

TEST(Obstacles, CircleArc) {
  std::vector<Vec2> pts;
  const ObstacleSet set{{}, {Circle{{0, 0}, 0.5}}};
  const Vec2 p{0.7, 0.0};
  sampleObstaclePoints(set, p, 0.3, 0.1, pts);
  // Half-angle from the law of cosines: cos b = (0.25 + 0.49 - 0.09) / 0.7; arc 2 * 0.5 * b.
  const double arc = 2.0 * 0.5 * std::acos(0.65 / 0.7);
  ASSERT_EQ(pts.size(), 2u + static_cast<std::size_t>(std::floor(arc / 0.1)));
  for (const Vec2& o : pts) {
    EXPECT_NEAR(std::hypot(o.x, o.y), 0.5, 1e-12);
    EXPECT_LE(dist(o, p), 0.3 + 1e-9);
  }
  EXPECT_NEAR(pts[0].y, -pts[1].y, 1e-12);  // symmetric about the direction to p
}

TEST(Obstacles, SmallCircleWhollyInRange) {
  std::vector<Vec2> pts;
  const ObstacleSet set{{}, {Circle{{0.1, 0.0}, 0.05}}};
  sampleObstaclePoints(set, {0.0, 0.0}, 0.3, 0.1, pts);
  const double circumference = 2.0 * std::numbers::pi * 0.05;
  EXPECT_EQ(pts.size(), static_cast<std::size_t>(std::ceil(circumference / 0.1)));
}

TEST(Obstacles, FarCircleAndInsideCircleGiveNothing) {
  std::vector<Vec2> pts;
  sampleObstaclePoints({{}, {Circle{{2, 0}, 0.5}}}, {0, 0}, 0.3, 0.1, pts);
  sampleObstaclePoints({{}, {Circle{{0, 0}, 2.0}}}, {0, 0}, 0.3, 0.1, pts);
  EXPECT_TRUE(pts.empty());
}

TEST(Obstacles, SensedObstaclesAreRelativeAndNear) {
  const ObstacleSet world{arenaWalls(5.0), {Circle{{0, 0}, 0.5}}};
  ObstacleSet local;
  senseObstacles(world, {4.8, 0.0}, 0.33, local);
  ASSERT_EQ(local.segments.size(), 1u);
  EXPECT_NEAR(local.segments[0].a.x, 0.2, 1e-12);  // right wall, relative to the robot
  EXPECT_TRUE(local.segments[0].line);
  EXPECT_TRUE(local.circles.empty());
  senseObstacles(world, {0.7, 0.0}, 0.33, local);
  EXPECT_TRUE(local.segments.empty());
  ASSERT_EQ(local.circles.size(), 1u);
  EXPECT_NEAR(local.circles[0].centre.x, -0.7, 1e-12);
  // Relative sampling gives the same points, shifted.
  std::vector<Vec2> abs_pts, rel_pts;
  sampleObstaclePoints(world, {0.75, 0.05}, 0.3, 0.1, abs_pts);
  sampleObstaclePoints(local, {0.05, 0.05}, 0.3, 0.1, rel_pts);
  ASSERT_EQ(abs_pts.size(), rel_pts.size());
  for (std::size_t i = 0; i < abs_pts.size(); ++i) EXPECT_NEAR(abs_pts[i].x, rel_pts[i].x + 0.7, 1e-12);
}

}  // namespace
}  // namespace grf
