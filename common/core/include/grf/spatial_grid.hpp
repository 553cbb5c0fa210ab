// Uniform grid over points for range queries in O(N) per step instead of O(N^2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grf/types.hpp"

namespace grf {

class SpatialGrid {
 public:
  // Rebuilds the grid over `points` with square cells of side `cell` (> 0).
  void build(const std::vector<Vec2>& points, double cell);

  // Appends to `out` every point j with |points[j] - p| <= r (r <= cell for one ring of cells;
  // larger r visits more rings), in cell order, not by index: sort if order matters. A row's
  // cells are consecutive, and so are their points: one run per row. Branch-free: each point of
  // a run is written and the count advanced by the test, so the distance test (taken about a
  // third of the time in a 3 x 3 block of cells) costs no mispredictions.
  void collectWithin(Vec2 p, double r, std::vector<std::uint32_t>& out) const {
    if (points_ == nullptr || points_->empty()) return;
    const int reach = reachFor(r);
    const int cx = cellX(p.x), cy = cellY(p.y);
    const double r2 = r * r;
    const int x0 = std::max(0, cx - reach), x1 = std::min(nx_ - 1, cx + reach);
    if (x0 > x1) return;
    for (int y = std::max(0, cy - reach); y <= std::min(ny_ - 1, cy + reach); ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * nx_;
      const std::uint32_t begin = start_[row + x0], end = start_[row + x1 + 1];
      const std::size_t base = out.size();
      out.resize(base + (end - begin));
      std::uint32_t* w = out.data() + base;
      std::size_t kept = 0;
      for (std::uint32_t k = begin; k < end; ++k) {
        const Vec2 d = cell_points_[k] - p;
        w[kept] = order_[k];
        kept += d.x * d.x + d.y * d.y <= r2 ? 1 : 0;
      }
      out.resize(base + kept);
    }
  }

  // Calls f(i, j) once for every unordered pair i < j with |points[i] - points[j]| <= r.
  // Cell by cell: the pairs within a cell, then those with the cells after it in its row and
  // in the rows after it within reach, so each pair is tested once and nothing is gathered.
  template <class F>
  void forEachPairWithin(double r, F&& f) const {
    if (points_ == nullptr || points_->empty()) return;
    const int reach = reachFor(r);
    if (reach < 0) return;
    const double r2 = r * r;
    // a and b are slots of cell_points_; f gets the points' indices, the smaller first.
    const auto pairsBetween = [&](std::uint32_t a0, std::uint32_t a1, std::uint32_t b0, std::uint32_t b1) {
      for (std::uint32_t a = a0; a < a1; ++a) {
        const Vec2 pa = cell_points_[a];
        const std::uint32_t i = order_[a];
        for (std::uint32_t b = std::max(b0, a + 1); b < b1; ++b) {
          const Vec2 d = cell_points_[b] - pa;
          if (d.x * d.x + d.y * d.y <= r2) {
            const std::uint32_t j = order_[b];
            if (i < j) {
              f(i, j);
            } else {
              f(j, i);
            }
          }
        }
      }
    };
    for (int cy = 0; cy < ny_; ++cy) {
      const std::size_t row = static_cast<std::size_t>(cy) * nx_;
      const int y1 = std::min(ny_ - 1, cy + reach);
      for (int cx = 0; cx < nx_; ++cx) {
        const std::uint32_t begin = start_[row + cx], end = start_[row + cx + 1];
        if (begin == end) continue;
        // This cell and the cells after it in the row: one run of slots.
        pairsBetween(begin, end, begin, start_[row + std::min(nx_ - 1, cx + reach) + 1]);
        const int x0 = std::max(0, cx - reach), x1 = std::min(nx_ - 1, cx + reach);
        for (int y = cy + 1; y <= y1; ++y) {
          const std::size_t other = static_cast<std::size_t>(y) * nx_;
          pairsBetween(begin, end, start_[other + x0], start_[other + x1 + 1]);
        }
      }
    }
  }

 private:
  // By the reciprocal of the side, not a division: its extra rounding is far inside the cells'
  // inflation (spatial_grid.cpp), so points at most r apart still lie ceil(r / cell_) cells apart.
  int cellX(double x) const { return clampCell(std::floor((x - min_x_) * inv_cell_), nx_); }
  int cellY(double y) const { return clampCell(std::floor((y - min_y_) * inv_cell_), ny_); }
  // Clamps in double before converting, so far-away, infinite or NaN coordinates stay defined.
  static int clampCell(double c, int n) {
    if (!(c > 0.0)) return 0;
    if (c >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<int>(c);
  }
  // Rings of cells to visit for radius r; capped so huge (or NaN) radii stay defined.
  int reachFor(double r) const {
    const double rc = std::ceil(r / cell_);
    const int most = nx_ + ny_;
    return rc >= 0.0 && rc < static_cast<double>(most) ? static_cast<int>(rc) : (rc < 0.0 ? -1 : most);
  }

  const std::vector<Vec2>* points_ = nullptr;
  double cell_ = 1.0, inv_cell_ = 1.0, min_x_ = 0.0, min_y_ = 0.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  // cell c holds order_[start_[c] .. start_[c+1])
  std::vector<std::uint32_t> order_;
  std::vector<Vec2> cell_points_;       // points[order_[k]]: a query reads its cells' points in a row
  std::vector<std::uint32_t> cell_of_;  // build(): each point's cell, computed once
};

}  // namespace grf
