#include "grf/sensing.hpp"

#include <algorithm>
#include <cmath>

#include "grf/random.hpp"

namespace grf {

SensingModel::SensingModel(const ModelParams& model, const NoiseParams& noise, ObstacleSet world_obstacles,
                           std::uint64_t seed, bool global_view)
    : model_(model),
      noise_(noise),
      obstacles_(std::move(world_obstacles)),
      seed_(seed),
      global_view_(global_view),
      pos_sigma_(noise.level * model.sensing_range / 3.0),
      vel_sigma_(noise.level * model.max_speed / 3.0) {
  // Neighbours are decided from noisy positions: look a little beyond lambda (6 sigma per
  // axis) so that robots which noise brings into range are considered too.
  search_range_ = model.sensing_range + 6.0 * std::sqrt(2.0) * pos_sigma_;
  // A candidate can move up to vmax dt (sqrt 2 for the box limit) before its obstacle
  // points are taken, so report obstacles that far beyond r_obs.
  obstacle_reach_ = model.obstacle_range + std::sqrt(2.0) * model.max_speed * model.dt + 1e-6;
}

void SensingModel::update(const SwarmState& state) {
  state_ = &state;
  const std::size_t n = state.robots.size();
  positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) positions_[i] = state.robots[i].position;
  grid_.build(positions_, search_range_);
  if (noise_.level > 0.0 && noise_.mode == NoiseMode::PerRobot) {
    // One noisy copy of each robot per step, shared by every observer.
    noisy_pos_.resize(n);
    noisy_vel_.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const RobotState& r = state.robots[j];
      RandomStream rs(seed_, r.id, state.step, Purpose::NoiseRobot);
      const double a = rs.normal(), b = rs.normal(), c = rs.normal(), d = rs.normal();
      noisy_pos_[j] = r.position + Vec2{a, b} * pos_sigma_;
      noisy_vel_[j] = r.velocity + Vec2{c, d} * vel_sigma_;
    }
  }
}

void SensingModel::sense(std::uint32_t index, Neighbourhood& out) const {
  const RobotState& self = state_->robots[index];
  out.self_id = self.id;
  out.self_group = self.group;
  out.step = state_->step;
  out.own_velocity = self.velocity;
  out.neighbours.clear();
  if (global_view_) {
    for (std::uint32_t j = 0; j < state_->robots.size(); ++j)
      if (j != index) out.neighbours.push_back({state_->robots[j].id, state_->robots[j].group, {}, {}});
  } else {
    grid_.forEachWithin(self.position, search_range_, [&](std::uint32_t j) {
      if (j != index) out.neighbours.push_back({state_->robots[j].id, state_->robots[j].group, {}, {}});
    });
  }
  std::sort(out.neighbours.begin(), out.neighbours.end(),
            [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; });
  const double range2 = model_.sensing_range * model_.sensing_range;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < out.neighbours.size(); ++k) {
    Neighbour nj = out.neighbours[k];
    const RobotState& other = state_->robots[nj.id];
    if (noise_.level <= 0.0) {
      nj.rel_position = other.position - self.position;
      nj.rel_velocity = other.velocity - self.velocity;
    } else if (noise_.mode == NoiseMode::PerObservation) {
      RandomStream rs(seed_, self.id, state_->step, Purpose::NoiseObservation, nj.id);
      const double a = rs.normal(), b = rs.normal(), c = rs.normal(), d = rs.normal();
      nj.rel_position = (other.position - self.position) + Vec2{a, b} * pos_sigma_;
      nj.rel_velocity = (other.velocity - self.velocity) + Vec2{c, d} * vel_sigma_;
    } else {
      nj.rel_position = noisy_pos_[nj.id] - self.position;
      nj.rel_velocity = noisy_vel_[nj.id] - self.velocity;
    }
    const Vec2 r = nj.rel_position;
    if (global_view_ || r.x * r.x + r.y * r.y <= range2) out.neighbours[kept++] = nj;
  }
  out.neighbours.resize(kept);
  senseObstacles(obstacles_, self.position, obstacle_reach_, out.obstacles);
}

}  // namespace grf
