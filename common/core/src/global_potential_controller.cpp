#include "grf/global_potential_controller.hpp"

#include <cmath>

#include "grf/potential.hpp"

namespace grf {

GlobalPotentialController::GlobalPotentialController(const ModelParams& model, const GlobalPotentialParams& params)
    : model_(model), params_(params) {}

Vec2 GlobalPotentialController::nextVelocity(const Neighbourhood& nb) {
  Vec2 force;
  for (const Neighbour& n : nb.neighbours) {  // canonical order: increasing id
    const double d = std::sqrt(n.rel_position.x * n.rel_position.x + n.rel_position.y * n.rel_position.y);
    if (!(d > 1e-9)) continue;
    const Vec2 dir = n.rel_position * (1.0 / d);
    double magnitude;
    if (n.group == nb.self_group) {
      magnitude = d - params_.same_distance;  // a spring: attracts when far, repels when close
    } else {
      const double gap = d - params_.other_distance;
      magnitude = gap < 0.0 ? gap : 0.0;  // repels only inside the larger distance
    }
    force = force + dir * (params_.gain * magnitude);
  }
  // Walls and obstacles: the same points the GRF obstacle term uses, pushing away with a
  // strength that grows as the robot gets closer.
  obstacles_.prepare(nb.obstacles);
  obstacles_.sample({0.0, 0.0}, model_.obstacle_range, model_.obstacle_spacing, [&](Vec2 o) {
    const double d = std::sqrt(o.x * o.x + o.y * o.y);
    if (d > 1e-9) force = force - o * (params_.gain * (model_.obstacle_range - d) / (d * d));
  });
  const Vec2 v = nb.own_velocity;
  const Vec2 accel = force - v * params_.damping;
  return limitSpeed(v + accel * model_.dt, model_.max_speed, model_.speed_limit);
}

}  // namespace grf
