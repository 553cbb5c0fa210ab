// What one robot senses at one step: the whole input of a controller (ARGoS-style:
// the controller never sees the world, DDS, or any absolute position).
#pragma once

#include <cstdint>
#include <vector>

#include "grf/obstacles.hpp"
#include "grf/types.hpp"

namespace grf {

struct Neighbour {
  std::uint32_t id = 0;
  std::uint32_t group = 0;
  Vec2 rel_position;  // q_j - q_i as sensed (noise included)
  Vec2 rel_velocity;  // v_j - v_i as sensed (noise included)
};

struct Neighbourhood {
  std::uint32_t self_id = 0;
  std::uint32_t self_group = 0;
  std::uint64_t step = 0;
  Vec2 own_velocity;                  // exact: a robot knows its own velocity
  std::vector<Neighbour> neighbours;  // canonical order: increasing id
  ObstacleSet obstacles;              // relative to the robot (it is at the origin)
};

}  // namespace grf
