// What one robot senses at one step: the whole input of a controller (ARGoS-style:
// the controller never sees the world or DDS, and only a controller that assumes global
// localisation reads its absolute position).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "grf/obstacles.hpp"
#include "grf/types.hpp"

namespace grf {

struct Neighbour {
  std::uint32_t id = 0;
  std::uint32_t group = 0;
  Vec2 rel_position;  // q_j - q_i as sensed (noise included)
  Vec2 rel_velocity;  // v_j - v_i as sensed (noise included)
  // The message the neighbour's controller published at its previous step (gossip, see
  // VelocityController::message): Neighbourhood::messages[message_begin, + message_size).
  std::uint32_t message_begin = 0;
  std::uint32_t message_size = 0;
};

struct Neighbourhood {
  std::uint32_t self_id = 0;
  std::uint32_t self_group = 0;
  std::uint64_t step = 0;
  Vec2 own_velocity;                  // exact: a robot knows its own velocity
  std::vector<Neighbour> neighbours;  // canonical order: increasing id
  ObstacleSet obstacles;              // relative to the robot (it is at the origin)
  // The robot's absolute position (global localisation). Only controllers that assume it
  // (pso-orca) read it; the others stay relative, as the robot senses.
  Vec2 own_position;
  // The neighbours' messages, one after the other (empty unless the controller sends them).
  std::vector<double> messages;

  std::span<const double> messageOf(const Neighbour& n) const {
    return std::span<const double>(messages).subspan(n.message_begin, n.message_size);
  }
};

}  // namespace grf
