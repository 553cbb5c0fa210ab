// Emulation of each robot's sensing from the true swarm state (world side): the range-limited
// neighbourhood with noise, and the obstacles near the robot. grf-sim and grf-world both use it.
#pragma once

#include <cstdint>
#include <vector>

#include "grf/neighbourhood.hpp"
#include "grf/neighbourhood_builder.hpp"
#include "grf/obstacles.hpp"
#include "grf/params.hpp"
#include "grf/spatial_grid.hpp"
#include "grf/types.hpp"

namespace grf {

class SensingModel {
 public:
  // global_view: every other robot is a neighbour, whatever its distance (for baselines that
  // assume global knowledge); otherwise those within sensing range.
  SensingModel(const ModelParams& model, const NoiseParams& noise, ObstacleSet world_obstacles, std::uint64_t seed,
               bool global_view = false);

  // Indexes the swarm of this step; must precede sense() for the step.
  void update(const SwarmState& state);

  // What robot `index` senses this step. Const and thread-safe after update().
  void sense(std::uint32_t index, Neighbourhood& out) const;

  // The robots' last messages, by index (VelocityController::message), handed to the robots
  // that sense them; null (the default): no messages. Read by sense(), not copied: keep them
  // alive and unchanged while robots sense.
  void setMessages(const std::vector<std::vector<double>>* messages) { messages_ = messages; }

  double positionSigma() const { return pos_sigma_; }
  double velocitySigma() const { return vel_sigma_; }

 private:
  NoiseParams noise_;
  NeighbourhoodBuilder builder_;
  std::uint64_t seed_;
  bool global_view_;
  double pos_sigma_, vel_sigma_, search_range_;
  const SwarmState* state_ = nullptr;
  const std::vector<std::vector<double>>* messages_ = nullptr;
  std::vector<Vec2> positions_;
  std::vector<Vec2> noisy_pos_, noisy_vel_;  // per-robot noise mode
  SpatialGrid grid_;
};

}  // namespace grf
