// SpatialGrid: range and pair queries must equal brute force on every kind of point set.
#include "grf/spatial_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using grf::SpatialGrid;
using grf::Vec2;

// Same inclusion test as the grid (squared distance of points[j] - p against r * r).
std::vector<std::uint32_t> bruteWithin(const std::vector<Vec2>& pts, Vec2 p, double r) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t j = 0; j < pts.size(); ++j) {
    const Vec2 d = pts[j] - p;
    if (d.x * d.x + d.y * d.y <= r * r) out.push_back(j);
  }
  return out;
}

// The grid's answer in visit order (collectWithin appends: what was in `out` before stays).
std::vector<std::uint32_t> visited(const SpatialGrid& g, Vec2 p, double r) {
  std::vector<std::uint32_t> out{7u, 9u};
  g.collectWithin(p, r, out);
  EXPECT_TRUE(out.size() >= 2 && out[0] == 7u && out[1] == 9u) << "collectWithin replaced what it appends to";
  out.erase(out.begin(), out.begin() + 2);
  return out;
}

std::vector<std::uint32_t> gridWithin(const SpatialGrid& g, Vec2 p, double r) {
  std::vector<std::uint32_t> out = visited(g, p, r);
  std::sort(out.begin(), out.end());
  return out;
}

// Checks every query point and radius against brute force, and that nothing is visited twice.
void expectQueriesMatch(const std::vector<Vec2>& pts, double cell, const std::vector<Vec2>& queries,
                        const std::vector<double>& radii) {
  SpatialGrid g;
  g.build(pts, cell);
  for (double r : radii) {
    for (const Vec2& q : queries) {
      const auto got = gridWithin(g, q, r);
      EXPECT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end())
          << "a point was visited twice (cell " << cell << ", r " << r << ")";
      EXPECT_EQ(got, bruteWithin(pts, q, r)) << "query (" << q.x << ", " << q.y << ") r " << r << " cell " << cell;
    }
  }
}

std::vector<Vec2> randomPoints(std::mt19937_64& rng, std::size_t n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Vec2> pts(n);
  for (auto& p : pts) p = {u(rng), u(rng)};
  return pts;
}

TEST(SpatialGridTest, RandomSetsMatchBruteForceForVariousCells) {
  std::mt19937_64 rng(12345);
  for (double cell : {0.05, 0.3, 1.0, 3.7, 50.0}) {
    auto pts = randomPoints(rng, 400, -5.0, 5.0);
    // Duplicates and points exactly on the box corners and edges.
    for (int k = 0; k < 20; ++k) pts.push_back(pts[static_cast<std::size_t>(k) * 7]);
    pts.push_back({-5.0, -5.0});
    pts.push_back({5.0, 5.0});
    pts.push_back({-5.0, 5.0});
    pts.push_back({5.0, -5.0});
    pts.push_back({0.0, 5.0});

    std::vector<Vec2> queries = randomPoints(rng, 60, -6.0, 6.0);         // some outside the box
    for (std::size_t k = 0; k < 40; ++k) queries.push_back(pts[k * 10]);  // on points
    for (Vec2 q : {Vec2{-5.0, -5.0}, Vec2{5.0, 5.0}, Vec2{5.0 + cell, 0.0}, Vec2{-5.0 - 0.5 * cell, 2.0},
                   Vec2{100.0, 100.0}, Vec2{-1e6, 3.0}}) {
      queries.push_back(q);
    }
    expectQueriesMatch(pts, cell, queries, {0.0, 0.5 * cell, cell, 1.5 * cell, 2.7 * cell});
  }
}

TEST(SpatialGridTest, LatticeAtExactlyTheCellSpacing) {
  // Points on a lattice of spacing == cell; queries of radius == cell hit neighbours exactly at
  // the boundary of the range and of the cells.
  for (double cell : {0.3, 0.1, 1.0 / 3.0, 0.7}) {
    std::vector<Vec2> pts;
    for (int i = -6; i <= 6; ++i) {
      for (int j = -6; j <= 6; ++j) pts.push_back({i * cell, j * cell});
    }
    expectQueriesMatch(pts, cell, pts, {cell, 2.0 * cell, std::sqrt(2.0) * cell});
  }
}

TEST(SpatialGridTest, HugeBoxRelativeToCellStaysCorrect) {
  std::mt19937_64 rng(7);
  auto pts = randomPoints(rng, 300, -1e6, 1e6);
  auto cluster = randomPoints(rng, 200, -0.5, 0.5);
  pts.insert(pts.end(), cluster.begin(), cluster.end());
  auto queries = randomPoints(rng, 30, -1.0, 1.0);
  for (std::size_t k = 0; k < 30; ++k) queries.push_back(pts[k]);
  expectQueriesMatch(pts, 0.01, queries, {0.01, 0.3, 5e4});
}

TEST(SpatialGridTest, DegenerateSets) {
  const std::vector<Vec2> none;
  SpatialGrid g;
  g.build(none, 0.3);
  int calls = 0;
  calls += static_cast<int>(visited(g, {0.0, 0.0}, 1.0).size());
  g.forEachPairWithin(1.0, [&](std::uint32_t, std::uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);

  expectQueriesMatch({{1.0, 2.0}}, 0.3, {{1.0, 2.0}, {1.2, 2.0}, {9.0, 9.0}}, {0.0, 0.3, 100.0});

  // Collinear (zero-height box) and all-identical points.
  std::vector<Vec2> line;
  line.reserve(100);
  for (int i = 0; i < 100; ++i) line.push_back({i * 0.173, 1.5});
  expectQueriesMatch(line, 0.3, line, {0.3, 0.5});
  expectQueriesMatch(line, 1e-4, line, {0.2, 1.0});
  const std::vector<Vec2> same(50, Vec2{0.25, -0.25});
  expectQueriesMatch(same, 0.3, {{0.25, -0.25}, {0.5, -0.25}, {0.6, 0.0}}, {0.0, 0.25, 0.3});
}

TEST(SpatialGridTest, FarAwayAndHugeQueriesAreDefined) {
  std::mt19937_64 rng(3);
  const auto pts = randomPoints(rng, 100, -2.0, 2.0);
  SpatialGrid g;
  g.build(pts, 0.3);
  EXPECT_TRUE(gridWithin(g, {1e300, -1e300}, 0.3).empty());
  EXPECT_TRUE(gridWithin(g, {std::numeric_limits<double>::infinity(), 0.0}, 0.3).empty());
  EXPECT_EQ(gridWithin(g, {0.0, 0.0}, 1e300).size(), pts.size());
  EXPECT_TRUE(gridWithin(g, {0.0, 0.0}, -1.0).empty());
}

TEST(SpatialGridTest, IndicesWithinACellAreInIncreasingOrder) {
  // All points in one cell: the visit order is exactly the index order (stable sort).
  std::vector<Vec2> pts;
  pts.reserve(64);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 0.01);
  for (int i = 0; i < 64; ++i) pts.push_back({u(rng), u(rng)});
  SpatialGrid g;
  g.build(pts, 1.0);
  const std::vector<std::uint32_t> seen = visited(g, {0.005, 0.005}, 0.5);
  ASSERT_EQ(seen.size(), pts.size());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));

  // And in general: the visit order of a query is the same on every rebuild.
  auto many = randomPoints(rng, 500, -3.0, 3.0);
  g.build(many, 0.3);
  const std::vector<std::uint32_t> first = visited(g, {0.1, 0.2}, 0.6);
  SpatialGrid h;
  h.build(many, 0.3);
  EXPECT_EQ(first, visited(h, {0.1, 0.2}, 0.6));
}

TEST(SpatialGridTest, EachPairVisitedOnce) {
  std::mt19937_64 rng(2024);
  for (double r : {0.1, 0.3, 0.75}) {
    auto pts = randomPoints(rng, 600, -4.0, 4.0);
    for (int k = 0; k < 10; ++k) pts.push_back(pts[static_cast<std::size_t>(k)]);  // duplicates
    SpatialGrid g;
    g.build(pts, 0.3);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
    g.forEachPairWithin(r, [&](std::uint32_t i, std::uint32_t j) {
      EXPECT_LT(i, j);
      got.emplace_back(i, j);
    });
    std::sort(got.begin(), got.end());
    EXPECT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << "a pair was visited twice";
    std::vector<std::pair<std::uint32_t, std::uint32_t>> want;
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
      for (std::uint32_t j = i + 1; j < pts.size(); ++j) {
        const Vec2 d = pts[j] - pts[i];
        if (d.x * d.x + d.y * d.y <= r * r) want.emplace_back(i, j);
      }
    }
    EXPECT_EQ(got, want) << "r " << r;
  }
}

TEST(SpatialGridTest, RebuildWithDifferentSizesReusesTheGrid) {
  std::mt19937_64 rng(5);
  SpatialGrid g;
  for (std::size_t n : {10u, 1000u, 3u, 400u}) {
    const auto pts = randomPoints(rng, n, -5.0, 5.0);
    g.build(pts, 0.3);
    for (std::size_t k = 0; k < n; k += 7) {
      EXPECT_EQ(gridWithin(g, pts[k], 0.3), bruteWithin(pts, pts[k], 0.3));
    }
  }
}

TEST(SpatialGridTest, RejectsBadCellSide) {
  const std::vector<Vec2> pts{{0.0, 0.0}};
  SpatialGrid g;
  EXPECT_THROW(g.build(pts, 0.0), std::invalid_argument);
  EXPECT_THROW(g.build(pts, -1.0), std::invalid_argument);
  EXPECT_THROW(g.build(pts, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
