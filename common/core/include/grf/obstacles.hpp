// Obstacles as geometry (segments and circles) and their sampling into points
// around a position, as the model's obstacle term needs (grf-model.md).
#pragma once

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
void sampleObstaclePoints(const ObstacleSet& obstacles, Vec2 p, double range, double spacing,
                          std::vector<Vec2>& out);

// The obstacles that can matter to a robot at `centre` (within `reach`), translated so that
// `centre` is the origin: what a range sensor reports. `out` is cleared first.
void senseObstacles(const ObstacleSet& world, Vec2 centre, double reach, ObstacleSet& out);

}  // namespace grf
