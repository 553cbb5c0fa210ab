#include "grf/neighbourhood_builder.hpp"

#include <cmath>
#include <utility>

namespace grf {

NeighbourhoodBuilder::NeighbourhoodBuilder(const ModelParams& model, ObstacleSet world_obstacles, bool global_view)
    : obstacles_(std::move(world_obstacles)),
      global_view_(global_view),
      range2_(model.sensing_range * model.sensing_range),
      obstacle_reach_(model.obstacle_range + std::sqrt(2.0) * model.max_speed * model.dt + 1e-6) {}

void NeighbourhoodBuilder::begin(Neighbourhood& out, std::uint32_t self_id, std::uint32_t self_group,
                                 std::uint64_t step, Vec2 own_velocity) const {
  out.self_id = self_id;
  out.self_group = self_group;
  out.step = step;
  out.own_velocity = own_velocity;
  out.neighbours.clear();
  out.messages.clear();
}

void NeighbourhoodBuilder::end(Neighbourhood& out, Vec2 self_position) const {
  senseObstacles(obstacles_, self_position, obstacle_reach_, out.obstacles);
}

}  // namespace grf
