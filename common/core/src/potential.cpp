#include "grf/potential.hpp"
#include "candidate_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grf {

GRF_CANDIDATE_LOOP void limitSpeeds(double* __restrict ux, double* __restrict uy, std::size_t n, double vmax,
                                    SpeedLimit kind) {
  if (kind == SpeedLimit::Box) {
    for (std::size_t k = 0; k < n; ++k) {
      const double s = boxLimitScale(ux[k], uy[k], vmax);
      ux[k] *= s;
      uy[k] *= s;
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double s = euclideanLimitScale(ux[k], uy[k], vmax);
      ux[k] *= s;
      uy[k] *= s;
    }
  }
}

Potential::Potential(const PotentialParams& p)
    : floor_(p.distance_floor),
      r0_(p.r0),
      inv_r0_(1.0 / p.r0),
      linear_(p.epsilon * 6.0 / (p.alpha - 6.0) * std::exp(p.alpha)),
      repulsive_(p.epsilon * p.alpha / (p.alpha - 6.0)),
      coulomb_(1.0 / (4.0 * std::numbers::pi * p.epsilon0)) {}

Vec2 limitSpeedSlow(Vec2 u, double vmax, SpeedLimit kind) {
  double x = std::isnan(u.x) ? 0.0 : u.x;
  double y = std::isnan(u.y) ? 0.0 : u.y;
  if (std::isinf(x) || std::isinf(y)) {
    // Only the infinite components set the direction.
    x = std::isinf(x) ? std::copysign(1.0, x) : 0.0;
    y = std::isinf(y) ? std::copysign(1.0, y) : 0.0;
    if (kind == SpeedLimit::Box) return {x * vmax, y * vmax};
    const double n = std::sqrt(x * x + y * y);
    return {x * (vmax / n), y * (vmax / n)};
  }
  if (kind == SpeedLimit::Box) {
    const double m = std::max(std::fabs(x), std::fabs(y));
    if (m > vmax) {
      const double s = vmax / m;
      return {x * s, y * s};
    }
    return {x, y};
  }
  double n = std::sqrt(x * x + y * y);
  if (std::isinf(n)) {  // huge finite components: normalise first so the norm is finite
    const double m = std::max(std::fabs(x), std::fabs(y));
    x /= m;
    y /= m;
    n = std::sqrt(x * x + y * y);
  }
  if (n > vmax) {
    const double s = vmax / n;
    return {x * s, y * s};
  }
  return {x, y};
}

}  // namespace grf
