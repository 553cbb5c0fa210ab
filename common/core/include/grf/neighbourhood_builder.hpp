#pragma once
// How a robot's Neighbourhood is assembled, whoever does the observing: the world's sensing
// emulation (true states, plus noise) and an agent in peer mode (its peers' published states)
// build it with the same rules, so a noise-free run is the same bit for bit either way:
// neighbours within lambda by increasing id, relative to the robot, and the obstacles near it.

#include <cstdint>
#include <span>

#include "grf/neighbourhood.hpp"
#include "grf/obstacles.hpp"
#include "grf/params.hpp"

namespace grf {

class NeighbourhoodBuilder {
 public:
  /// `global_view`: every robot offered is a neighbour, whatever its distance (baselines that
  /// assume global knowledge).
  NeighbourhoodBuilder(const ModelParams& model, ObstacleSet world_obstacles, bool global_view = false);

  /// Starts robot `self_id`'s neighbourhood of `step`, with no neighbours yet.
  void begin(Neighbourhood& out, std::uint32_t self_id, std::uint32_t self_group, std::uint64_t step,
             Vec2 own_velocity) const;
  /// Robot `id` as observed (relative position and velocity, noise included) with the message
  /// its controller last published: kept when within the sensing range. Offer robots by
  /// increasing id.
  void offer(Neighbourhood& out, std::uint32_t id, std::uint32_t group, Vec2 rel_position, Vec2 rel_velocity,
             std::span<const double> message = {}) const {
    if (global_view_ || rel_position.x * rel_position.x + rel_position.y * rel_position.y <= range2_) {
      out.neighbours.push_back({id, group, rel_position, rel_velocity, static_cast<std::uint32_t>(out.messages.size()),
                                static_cast<std::uint32_t>(message.size())});
      out.messages.insert(out.messages.end(), message.begin(), message.end());
    }
  }
  /// The obstacles near the robot at `self_position`.
  void end(Neighbourhood& out, Vec2 self_position) const;

  /// r_obs plus the farthest a candidate moves in one step (sqrt 2 vmax dt, the box limit):
  /// a candidate's obstacle points are taken after it moved.
  double obstacleReach() const { return obstacle_reach_; }

 private:
  ObstacleSet obstacles_;
  bool global_view_;
  double range2_;
  double obstacle_reach_;
};

}  // namespace grf
