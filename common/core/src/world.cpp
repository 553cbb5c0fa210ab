#include "grf/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grf/potential.hpp"
#include "grf/random.hpp"

namespace grf {

SwarmState initialState(const Scenario& scenario) {
  SwarmState state;
  state.step = 0;
  const std::vector<std::uint32_t> groups = scenario.groupOfRobots();
  const double extent = scenario.init.spread * scenario.arena_half_width;
  const ModelParams& mp = scenario.model;
  state.robots.resize(groups.size());
  for (std::uint32_t i = 0; i < groups.size(); ++i) {
    RandomStream rs(scenario.seed, i, 0, Purpose::InitialState);
    RobotState& r = state.robots[i];
    r.id = i;
    r.group = groups[i];
    r.position.x = rs.uniform(-extent, extent);
    r.position.y = rs.uniform(-extent, extent);
    const double vx = rs.uniform(-extent, extent);
    const double vy = rs.uniform(-extent, extent);
    r.velocity = limitSpeed({vx, vy}, mp.max_speed, mp.speed_limit);
  }
  return state;
}

namespace {

// world.contact push-out: the robot nearest to `p` (ties to the lowest id) among the others as
// they are now, those before `self` moved this step and the rest not yet (the published minimal
// baseline updates in place, in index order). Within `contact` of it, `p` goes to exactly that
// distance on the ray from it through `p` (to its -x side if they coincide: atan2(0, 0) = 0).
Vec2 pushOut(const SwarmState& state, std::size_t self, Vec2 p, double contact) {
  std::size_t nearest = self;
  double nearest_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < state.robots.size(); ++j) {
    if (j == self) continue;
    const Vec2 d = state.robots[j].position - p;
    const double d2 = d.x * d.x + d.y * d.y;
    if (d2 < nearest_d2) {
      nearest_d2 = d2;
      nearest = j;
    }
  }
  if (nearest == self || std::sqrt(nearest_d2) > contact) return p;
  const Vec2 k = state.robots[nearest].position;
  const double towards_k = std::atan2(k.y - p.y, k.x - p.x);
  return {k.x - contact * std::cos(towards_k), k.y - contact * std::sin(towards_k)};
}

}  // namespace

void integrate(SwarmState& state, const std::vector<Vec2>& commands, const Scenario& scenario) {
  const ModelParams& mp = scenario.model;
  const WorldParams& world = scenario.world;
  const double w = scenario.arena_half_width - world.wall_margin;
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    RobotState& r = state.robots[i];
    r.velocity = limitSpeed(commands[i], mp.max_speed, mp.speed_limit);
    Vec2 p = r.position + r.velocity * mp.dt;
    if (world.walls == WallMode::Solid) {
      // Walls are solid: a robot that the potential did not stop stays on the arena's edge
      // (minus the margin: a body of radius r keeps its centre r inside).
      p.x = std::clamp(p.x, -w, w);
      p.y = std::clamp(p.y, -w, w);
    }
    // After the clamp and not clamped again, as in the published minimal baseline.
    if (world.contact == ContactMode::PushOut) p = pushOut(state, i, p, world.contact_distance);
    r.position = p;
  }
  ++state.step;
}

}  // namespace grf
