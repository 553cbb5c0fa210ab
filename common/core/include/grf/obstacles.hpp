// Obstacles as geometry (segments and circles) and their sampling into points
// around a position, as the model's obstacle term needs (grf-model.md).
#pragma once

#include <cmath>
#include <vector>

#include "grf/types.hpp"

namespace grf {

// A segment from a to b; with `line` set, the whole infinite line through a and b
// (the arena walls, as the reference model intersects wall lines).
struct Segment {
  Vec2 a;
  Vec2 b;
  bool line = false;
};

struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

// The obstacles of an arena, or the part of them a robot senses (then relative to the robot).
struct ObstacleSet {
  std::vector<Segment> segments;
  std::vector<Circle> circles;
  bool empty() const { return segments.empty() && circles.empty(); }
};

// The four walls of the square arena [-w, w]^2 as lines, each running towards increasing
// coordinates so that a chord's "lower end" is its first end.
std::vector<Segment> arenaWalls(double half_width);

// A polygon's closed boundary as segments (vertices in order).
std::vector<Segment> polygonEdges(const std::vector<Vec2>& vertices);

// Appends to `out` the obstacle points within `range` of `p`: for every segment, the chord
// that the circle of radius `range` around p cuts from it (clipped unless it is a line), as its two
// end points plus points every `spacing` strictly inside, from `spacing` past its first end;
// for every circle, the arc of its boundary inside that circle, sampled the same way along the
// arc. Deterministic order: segments first in order, then circles.
void sampleObstaclePoints(const ObstacleSet& obstacles, Vec2 p, double range, double spacing, std::vector<Vec2>& out);

// An ObstacleSet with each segment's direction and length computed once, so that sampling
// around many candidate positions (the sampler's batch) only does the per-position work.
// sampleObstaclePoints() is this, so both give the same points.
class PreparedObstacles {
 public:
  void prepare(const ObstacleSet& set);
  bool empty() const { return lines_.empty() && circles_.empty(); }

  // Calls emit(point) for every obstacle point within `range` of p, in the order documented
  // at sampleObstaclePoints().
  template <class Emit>
  void sample(Vec2 p, double range, double spacing, Emit&& emit) const {
    for (const Line& l : lines_) {
      if (l.length <= 0.0) {  // a degenerate segment is a point
        const Vec2 d = l.a - p;
        if (std::sqrt(d.x * d.x + d.y * d.y) <= range) emit(l.a);
        continue;
      }
      const Vec2 ap = p - l.a;
      const double foot = ap.x * l.t.x + ap.y * l.t.y;
      const double h = std::fabs(ap.x * l.t.y - ap.y * l.t.x);
      if (h > range) continue;
      const double half = std::sqrt(range * range - h * h);
      double lo = foot - half, hi = foot + half;
      if (!l.line) {
        lo = lo > 0.0 ? lo : 0.0;
        hi = hi < l.length ? hi : l.length;
        if (lo > hi) continue;
      }
      // Both chord ends, then every `spacing` strictly inside from the lower end.
      emit(l.a + l.t * lo);
      if (hi > lo) emit(l.a + l.t * hi);
      for (double s = lo + spacing; s < hi; s += spacing) emit(l.a + l.t * s);
    }
    for (const Circle& c : circles_) sampleCircle(c, p, range, spacing, emit);
  }

 private:
  struct Line {
    Vec2 a, t;  // first end and unit direction
    double length = 0.0;
    bool line = false;
  };
  template <class Emit>
  static void sampleCircle(const Circle& c, Vec2 p, double range, double spacing, Emit& emit) {
    const double rho = c.radius;
    if (!(rho > 0.0)) return;
    const Vec2 cp = p - c.centre;
    const double dist = std::sqrt(cp.x * cp.x + cp.y * cp.y);
    if (dist > range + rho || dist + range < rho) return;  // no boundary point within range
    auto at = [&](double angle) { return c.centre + Vec2{std::cos(angle), std::sin(angle)} * rho; };
    if (dist + rho <= range) {  // the whole boundary is in range
      const double circumference = 2.0 * 3.14159265358979323846 * rho;
      for (double s = 0.0; s < circumference; s += spacing) emit(at(s / rho));
      return;
    }
    // The arc within range, centred on the direction towards p (law of cosines).
    const double centre_angle = std::atan2(cp.y, cp.x);
    double cos_half = (rho * rho + dist * dist - range * range) / (2.0 * rho * dist);
    cos_half = cos_half < -1.0 ? -1.0 : (cos_half > 1.0 ? 1.0 : cos_half);
    const double half = std::acos(cos_half);
    const double lo = centre_angle - half, hi = centre_angle + half;
    emit(at(lo));
    if (hi > lo) emit(at(hi));
    const double step = spacing / rho;
    for (double a = lo + step; a < hi; a += step) emit(at(a));
  }

  std::vector<Line> lines_;
  std::vector<Circle> circles_;
};

// The obstacles that can matter to a robot at `centre` (within `reach`), translated so that
// `centre` is the origin: what a range sensor reports. `out` is cleared first.
void senseObstacles(const ObstacleSet& world, Vec2 centre, double reach, ObstacleSet& out);

}  // namespace grf
