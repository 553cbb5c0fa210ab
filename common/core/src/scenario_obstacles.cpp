#include "scenario_obstacles.hpp"

#include <cmath>

#include "grf/yaml_text.hpp"

namespace grf {
namespace {

using yaml::formatDouble;

Vec2 point(const yaml::Value& v) {
  const YAML::Node& n = v.node();
  if (!n.IsSequence() || n.size() != 2) {
    v.error("expected a point [x, y], got " + yaml::describe(n));
  }
  yaml::Value x(v.source(), n[0], v.key() + "[0]", n[0].Mark());
  yaml::Value y(v.source(), n[1], v.key() + "[1]", n[1].Mark());
  return {x.number(yaml::kAny), y.number(yaml::kAny)};
}

std::string pointText(Vec2 p) {
  // Appended piece by piece: "[" + std::string trips GCC 12's -Wrestrict false positive.
  std::string out = "[";
  out += formatDouble(p.x);
  out += ", ";
  out += formatDouble(p.y);
  return out + "]";
}

bool sameSegments(const std::vector<Segment>& a, const std::vector<Segment>& b, std::size_t at) {
  if (at + a.size() > b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i].a == b[at + i].a) || !(a[i].b == b[at + i].b)) return false;
  }
  return true;
}

}  // namespace

ObstacleSet readObstacles(const yaml::Value& list, double w) {
  const yaml::Source& src = list.source();
  const std::string arena =
      "[-" + formatDouble(w) + ", " + formatDouble(w) + "]^2 (arena.half_width " + formatDouble(w) + ")";
  ObstacleSet obstacles;
  if (list.node().IsNull()) return obstacles;
  if (!list.node().IsSequence()) {
    list.error("expected a list of obstacles, got " + yaml::describe(list.node()));
  }
  const YAML::Node& items = list.node();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YAML::Node item = items[i];
    const std::string key = list.key() + "[" + std::to_string(i) + "]";
    if (!item.IsMap() || item.size() != 1) {
      yaml::fail(src, key, item.Mark(),
                 "expected exactly one of circle: {x, y, radius}, polygon: [[x, y], ...] or "
                 "segment: [[x, y], [x, y]], got " +
                     yaml::describe(item));
    }
    const YAML::Node kind_node = item.begin()->first;
    const YAML::Node body = item.begin()->second;
    const std::string kind = kind_node.IsScalar() ? kind_node.Scalar() : std::string();
    std::string bkey = key;
    bkey += ".";
    bkey += kind;
    const YAML::Mark bmark = body.IsScalar() ? body.Mark() : kind_node.Mark();
    if (kind == "circle") {
      yaml::Section c(src, body, bkey, bmark, {"x", "y", "radius"});
      if (!body.IsMap()) {
        yaml::fail(src, bkey, bmark, "expected a map {x, y, radius}, got " + yaml::describe(body));
      }
      for (const char* req : {"x", "y", "radius"}) {
        if (!c.has(req)) yaml::fail(src, bkey, bmark, std::string("missing key '") + req + "'");
      }
      Circle circle;
      circle.centre.x = c.get("x")->number(yaml::kAny);
      circle.centre.y = c.get("y")->number(yaml::kAny);
      circle.radius = c.get("radius")->number(yaml::kPositive);
      if (std::abs(circle.centre.x) + circle.radius > w || std::abs(circle.centre.y) + circle.radius > w) {
        yaml::fail(src, bkey, bmark, "the circle must lie inside the arena " + arena);
      }
      obstacles.circles.push_back(circle);
    } else if (kind == "polygon" || kind == "segment") {
      const bool polygon = kind == "polygon";
      if (!body.IsSequence() || (polygon ? body.size() < 3 : body.size() != 2)) {
        yaml::fail(src, bkey, bmark,
                   std::string(polygon ? "expected a list of at least 3 points [x, y]"
                                       : "expected a list of 2 points [x, y]") +
                       ", got " + yaml::describe(body) +
                       (body.IsSequence() ? " of " + std::to_string(body.size()) : std::string()));
      }
      std::vector<Vec2> pts;
      for (std::size_t j = 0; j < body.size(); ++j) {
        const std::string pkey = bkey + "[" + std::to_string(j) + "]";
        const YAML::Node pn = body[j];
        Vec2 p = point(yaml::Value(src, pn, pkey, pn.Mark()));
        if (std::abs(p.x) > w || std::abs(p.y) > w) {
          yaml::fail(src, pkey, pn.Mark(), "the point must lie inside the arena " + arena);
        }
        pts.push_back(p);
      }
      for (std::size_t j = 0; j < pts.size(); ++j) {
        const std::size_t next = (j + 1) % pts.size();
        if (!polygon && next == 0) break;
        if (pts[j] == pts[next]) {
          const std::size_t at = next == 0 ? j : next;
          const std::string pkey = bkey + "[" + std::to_string(at) + "]";
          yaml::fail(src, pkey, body[at].Mark(),
                     next == 0 ? "the last point repeats the first (a polygon is closed "
                                 "automatically)"
                               : "repeats the previous point (zero-length edge)");
        }
      }
      if (polygon) {
        auto edges = polygonEdges(pts);
        obstacles.segments.insert(obstacles.segments.end(), edges.begin(), edges.end());
      } else {
        obstacles.segments.push_back({pts[0], pts[1]});
      }
    } else {
      yaml::fail(src, kind.empty() ? key : bkey, kind_node.Mark(),
                 "unknown obstacle kind (allowed: circle, polygon, segment)");
    }
  }
  return obstacles;
}

std::vector<std::string> obstacleItems(const ObstacleSet& obstacles) {
  // Segments first, then circles, so reading restores both lists in order.
  std::vector<std::string> items;
  const auto& segs = obstacles.segments;
  std::size_t i = 0;
  while (i < segs.size()) {
    // The longest closed chain from segment i that polygonEdges() of its vertices reproduces.
    std::size_t used = 0;
    std::vector<Vec2> verts{segs[i].a};
    for (std::size_t j = i; j < segs.size(); ++j) {
      if (j > i && !(segs[j].a == segs[j - 1].b)) break;
      if (j >= i + 2 && segs[j].b == segs[i].a) {
        if (sameSegments(polygonEdges(verts), segs, i)) used = j - i + 1;
        break;
      }
      verts.push_back(segs[j].b);
    }
    if (used > 0) {
      std::string item = "polygon: [";
      for (std::size_t k = 0; k < verts.size(); ++k) item += (k ? ", " : "") + pointText(verts[k]);
      items.push_back(item + "]");
      i += used;
    } else {
      items.push_back("segment: [" + pointText(segs[i].a) + ", " + pointText(segs[i].b) + "]");
      ++i;
    }
  }
  for (const auto& c : obstacles.circles) {
    items.push_back("circle: {x: " + formatDouble(c.centre.x) + ", y: " + formatDouble(c.centre.y) +
                    ", radius: " + formatDouble(c.radius) + "}");
  }
  return items;
}

}  // namespace grf
