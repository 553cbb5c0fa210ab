// Plain value types shared by the world, the agent core and the metrics.
#pragma once

#include <cstdint>
#include <vector>

namespace grf {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

// One robot's true state, as the world keeps it.
struct RobotState {
  std::uint32_t id = 0;
  std::uint32_t group = 0;
  Vec2 position;
  Vec2 velocity;
};

// The whole swarm at one step: states indexed by robot id.
struct SwarmState {
  std::uint64_t step = 0;
  std::vector<RobotState> robots;
};

}  // namespace grf
