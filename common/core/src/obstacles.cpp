#include "grf/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grf {
namespace {

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::sqrt(dot(a, a)); }

// Points of the parameter interval [lo, hi] along a + t s: both ends, then every `spacing`
// strictly inside, from lo + spacing.
void emitChord(Vec2 a, Vec2 t, double lo, double hi, double spacing, std::vector<Vec2>& out) {
  out.push_back(a + t * lo);
  if (hi > lo) out.push_back(a + t * hi);
  for (double s = lo + spacing; s < hi; s += spacing) out.push_back(a + t * s);
}

void segmentPoints(const Segment& seg, Vec2 p, double range, double spacing, std::vector<Vec2>& out) {
  const Vec2 d = seg.b - seg.a;
  const double length = norm(d);
  if (!(length > 0.0)) {
    if (norm(seg.a - p) <= range) out.push_back(seg.a);
    return;
  }
  const Vec2 t = d * (1.0 / length);
  const Vec2 ap = p - seg.a;
  const double foot = dot(ap, t);
  const double h = std::fabs(ap.x * t.y - ap.y * t.x);
  if (h > range) return;
  const double half = std::sqrt(range * range - h * h);
  double lo = foot - half, hi = foot + half;
  if (!seg.line) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, length);
    if (lo > hi) return;
  }
  emitChord(seg.a, t, lo, hi, spacing, out);
}

void circlePoints(const Circle& c, Vec2 p, double range, double spacing, std::vector<Vec2>& out) {
  const double rho = c.radius;
  if (!(rho > 0.0)) return;
  const Vec2 cp = p - c.centre;
  const double dist = norm(cp);
  if (dist > range + rho || dist + range < rho) return;  // no boundary point within range
  auto at = [&](double angle) { return c.centre + Vec2{std::cos(angle), std::sin(angle)} * rho; };
  if (dist + rho <= range) {  // the whole boundary is in range
    const double circumference = 2.0 * std::numbers::pi * rho;
    for (double s = 0.0; s < circumference; s += spacing) out.push_back(at(s / rho));
    return;
  }
  // Arc of the boundary within range, centred on the direction towards p (law of cosines).
  const double centre_angle = std::atan2(cp.y, cp.x);
  const double cos_half = std::clamp((rho * rho + dist * dist - range * range) / (2.0 * rho * dist), -1.0, 1.0);
  const double half = std::acos(cos_half);
  const double lo = centre_angle - half, hi = centre_angle + half;
  out.push_back(at(lo));
  if (hi > lo) out.push_back(at(hi));
  const double step = spacing / rho;
  for (double a = lo + step; a < hi; a += step) out.push_back(at(a));
}

double distanceToSegment(const Segment& seg, Vec2 p) {
  const Vec2 d = seg.b - seg.a;
  const double l2 = dot(d, d);
  if (!(l2 > 0.0)) return norm(p - seg.a);
  double s = dot(p - seg.a, d) / l2;
  if (!seg.line) s = std::clamp(s, 0.0, 1.0);
  return norm(p - (seg.a + d * s));
}

}  // namespace

std::vector<Segment> arenaWalls(double w) {
  return {
      {{-w, -w}, {w, -w}, true},  // bottom, y = -w
      {{w, -w}, {w, w}, true},    // right, x = w
      {{-w, w}, {w, w}, true},    // top, y = w
      {{-w, -w}, {-w, w}, true},  // left, x = -w
  };
}

std::vector<Segment> polygonEdges(const std::vector<Vec2>& v) {
  std::vector<Segment> edges;
  if (v.size() < 2) return edges;
  for (std::size_t i = 0; i < v.size(); ++i) edges.push_back({v[i], v[(i + 1) % v.size()], false});
  return edges;
}

void sampleObstaclePoints(const ObstacleSet& obstacles, Vec2 p, double range, double spacing,
                          std::vector<Vec2>& out) {
  for (const Segment& s : obstacles.segments) segmentPoints(s, p, range, spacing, out);
  for (const Circle& c : obstacles.circles) circlePoints(c, p, range, spacing, out);
}

void senseObstacles(const ObstacleSet& world, Vec2 centre, double reach, ObstacleSet& local) {
  local.segments.clear();
  local.circles.clear();
  for (const Segment& s : world.segments) {
    if (distanceToSegment(s, centre) <= reach) local.segments.push_back({s.a - centre, s.b - centre, s.line});
  }
  for (const Circle& c : world.circles) {
    if (std::fabs(norm(c.centre - centre) - c.radius) <= reach) local.circles.push_back({c.centre - centre, c.radius});
  }
}

}  // namespace grf
