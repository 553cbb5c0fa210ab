// SpatialGrid::build: a stable counting sort of point indices into square cells.
#include "grf/spatial_grid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grf {

namespace {

// Cells are made a hair larger than asked so that a query of radius exactly `cell` (the usual
// case) never needs a second ring because of rounding in (x - min) * (1 / cell): two points at
// most r apart then always lie in cells at most ceil(r / cell_) apart. Two points' cell
// coordinates q carry independent roundings (the subtraction and the product) of at most 2 ulp(q)
// together, under 1e-8 while q < 2^24: cells are capped at 4n + 16, so for n under 4 million.
constexpr double kCellInflation = 1.0 + 1e-8;

double cellsAlong(double extent, double side) { return std::floor(extent / side) + 1.0; }

}  // namespace

void SpatialGrid::build(const std::vector<Vec2>& points, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw std::invalid_argument("SpatialGrid::build: cell side must be finite and > 0, got " + std::to_string(cell));
  }
  if (points.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("SpatialGrid::build: too many points");
  }
  points_ = &points;
  const std::size_t n = points.size();

  // Bounding box of the (non-NaN) points.
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const Vec2& p : points) {
    if (p.x < min_x) min_x = p.x;
    if (p.x > max_x) max_x = p.x;
    if (p.y < min_y) min_y = p.y;
    if (p.y > max_y) max_y = p.y;
  }
  if (!(min_x <= max_x)) min_x = max_x = 0.0;  // no point with a usable x
  if (!(min_y <= max_y)) min_y = max_y = 0.0;
  const double w = max_x - min_x, h = max_y - min_y;

  double side = cell * kCellInflation;
  const double cap = 4.0 * static_cast<double>(n) + 16.0;
  if (!std::isfinite(w) || !std::isfinite(h) || !std::isfinite(min_x) || !std::isfinite(min_y)) {
    // Infinite extent: one cell of infinite side; queries then scan every point (still exact).
    min_x_ = std::isfinite(min_x) ? min_x : 0.0;
    min_y_ = std::isfinite(min_y) ? min_y : 0.0;
    cell_ = std::numeric_limits<double>::infinity();
    inv_cell_ = 0.0;
    nx_ = ny_ = 1;
  } else {
    if (cellsAlong(w, side) * cellsAlong(h, side) > cap) {
      // Enlarge the cells so that (w/s + 1)(h/s + 1) <= cap: solve for t = 1/s.
      double t;
      if (w > 0.0 && h > 0.0) {
        const double a = w * h, b = w + h, c = 1.0 - cap;
        t = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
      } else {
        t = (cap - 1.0) / (w + h);
      }
      side = std::max(side, 1.0 / t);
      while (cellsAlong(w, side) * cellsAlong(h, side) > cap) side *= 1.0 + 1e-6;
    }
    min_x_ = min_x;
    min_y_ = min_y;
    cell_ = side;
    inv_cell_ = 1.0 / side;
    nx_ = static_cast<int>(cellsAlong(w, side));
    ny_ = static_cast<int>(cellsAlong(h, side));
  }

  // Stable counting sort: count into start_[c + 1], prefix-sum to the cell starts, scatter in
  // increasing index order using start_[c] as the cursor, then shift the starts back.
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(cells + 1, 0);
  order_.resize(n);
  cell_points_.resize(n);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = points[i];
    const std::size_t c =
        static_cast<std::size_t>(cellY(p.y)) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cellX(p.x));
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 1; c <= cells; ++c) start_[c] += start_[c - 1];
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = start_[cell_of_[i]]++;
    order_[k] = static_cast<std::uint32_t>(i);
    cell_points_[k] = points[i];
  }
  for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace grf
