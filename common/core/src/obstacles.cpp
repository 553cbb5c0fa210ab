#include "grf/obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace grf {
namespace {

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::sqrt(dot(a, a)); }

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

void PreparedObstacles::prepare(const ObstacleSet& set) {
  lines_.clear();
  for (const Segment& s : set.segments) {
    const Vec2 d = s.b - s.a;
    const double length = norm(d);
    Line l;
    l.a = s.a;
    l.length = length > 0.0 ? length : 0.0;
    l.t = length > 0.0 ? d * (1.0 / length) : Vec2{};
    l.line = s.line;
    lines_.push_back(l);
  }
  circles_ = set.circles;
}

void sampleObstaclePoints(const ObstacleSet& obstacles, Vec2 p, double range, double spacing, std::vector<Vec2>& out) {
  PreparedObstacles prepared;
  prepared.prepare(obstacles);
  prepared.sample(p, range, spacing, [&](Vec2 o) { out.push_back(o); });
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
