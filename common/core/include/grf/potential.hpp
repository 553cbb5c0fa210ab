// The Coulomb-Buckingham pair potential Phi(r, c) of grf-model.md, and the speed limits.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "grf/params.hpp"
#include "grf/types.hpp"

namespace grf {

// Phi(r, c) = eps (6/(a-6) e^a (1 - r/r0) - a/(a-6) (r0/r)^6) + c / (4 pi eps0 r),
// with r floored by +distance_floor. Coefficients are precomputed once.
class Potential {
 public:
  explicit Potential(const PotentialParams& p);

  double operator()(double r, double charge) const {
    const double rr = r + floor_;
    const double inv = 1.0 / rr;
    const double t = r0_ * inv;
    const double t2 = t * t;
    const double t6 = t2 * t2 * t2;
    return linear_ * (1.0 - rr * inv_r0_) - repulsive_ * t6 + charge * coulomb_ * inv;
  }

  // The coefficients operator() uses, for loops written out in vector intrinsics that must
  // compute exactly what it computes.
  struct Coefficients {
    double floor, r0, inv_r0, linear, repulsive, coulomb;
  };
  Coefficients coefficients() const { return {floor_, r0_, inv_r0_, linear_, repulsive_, coulomb_}; }

 private:
  double floor_, r0_, inv_r0_, linear_, repulsive_, coulomb_;
};

// The factor limitSpeeds() scales a finite u by: 1 within the limit (x * 1.0 is x), else the
// limit over the box or Euclidean norm. Branch-free, so loops of it vectorise.
inline double boxLimitScale(double x, double y, double vmax) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double m = ax > ay ? ax : ay;
  return m > vmax ? vmax / m : 1.0;
}

inline double euclideanLimitScale(double x, double y, double vmax) {
  const double n2 = x * x + y * y;
  return n2 > vmax * vmax ? vmax / std::sqrt(n2) : 1.0;
}

// limitSpeed() over arrays of finite candidates, branch-free and vectorised; the same results
// as limitSpeed() on each (used for the sampler's proposals).
void limitSpeeds(double* ux, double* uy, std::size_t n, double vmax, SpeedLimit kind);

// The cases limitSpeed() does not settle inline: over the limit, NaN, infinite.
Vec2 limitSpeedSlow(Vec2 u, double vmax, SpeedLimit kind);

// Box limit: if max(|x|,|y|) > vmax, scale by vmax / max(|x|,|y|). Euclidean: |u| <= vmax.
// Never produces NaN: NaN components become 0, infinite ones keep their sign at the limit.
// Inline fast path: it runs for every proposal. Comparisons with NaN are false, so NaN
// always takes the slow path.
inline Vec2 limitSpeed(Vec2 u, double vmax, SpeedLimit kind) {
  if (kind == SpeedLimit::Box) {
    const double ax = std::fabs(u.x), ay = std::fabs(u.y);
    if (ax <= vmax && ay <= vmax) return u;
    constexpr double kMax = std::numeric_limits<double>::max();
    if (ax <= kMax && ay <= kMax) {  // finite and over the limit (NaN fails both tests)
      const double s = vmax / (ax > ay ? ax : ay);
      return {u.x * s, u.y * s};
    }
  } else if (u.x * u.x + u.y * u.y <= vmax * vmax) {
    return u;
  }
  return limitSpeedSlow(u, vmax, kind);
}

}  // namespace grf
