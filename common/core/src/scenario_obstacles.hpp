// arena.obstacles of a scenario file: a list of circle: {x, y, radius}, polygon: [[x, y], ...]
// and segment: [[x, y], [x, y]], each inside the arena.
#pragma once

#include <string>
#include <vector>

#include "grf/obstacles.hpp"
#include "grf/yaml_read.hpp"

namespace grf {

// The obstacles of the list `list` (null: none), checked against the arena [-w, w]^2.
ObstacleSet readObstacles(const yaml::Value& list, double half_width);

// The obstacles as one-line list items that readObstacles() reads back to the same lists:
// polygons where polygonEdges() reproduces the segments exactly, else single segments; then
// circles.
std::vector<std::string> obstacleItems(const ObstacleSet& obstacles);

}  // namespace grf
