// The two stops a command to a real robot must pass, whoever applies them: the bridge for every
// robot (grf/world/bridge_safety.hpp) and an onboard agent for its own (grf/agent/onboard.hpp).
// Both let a stopped robot move out of trouble by itself, so that a stop never freezes a swarm.
#pragma once

#include <cmath>

#include "grf/types.hpp"

namespace grf {

/// Velocity u at point p leaves (or keeps out of) the arena [-w, w]^2: p is outside on an axis
/// and u does not lead back in on it.
inline bool leavesArena(Vec2 p, Vec2 u, double half_width) {
  return (std::abs(p.x) > half_width && u.x * p.x >= 0.0) || (std::abs(p.y) > half_width && u.y * p.y >= 0.0);
}

/// Velocity u brings a robot closer to a neighbour at relative position `rel` (neighbour minus
/// robot) that is already nearer than `stop_distance`.
inline bool approachesTooClose(Vec2 rel, Vec2 u, double stop_distance) {
  return rel.x * rel.x + rel.y * rel.y < stop_distance * stop_distance && u.x * rel.x + u.y * rel.y > 0.0;
}

}  // namespace grf
