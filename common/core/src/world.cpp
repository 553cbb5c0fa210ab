#include "grf/world.hpp"

#include <algorithm>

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

void integrate(SwarmState& state, const std::vector<Vec2>& commands, const Scenario& scenario) {
  const ModelParams& mp = scenario.model;
  const double w = scenario.arena_half_width;
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    RobotState& r = state.robots[i];
    r.velocity = limitSpeed(commands[i], mp.max_speed, mp.speed_limit);
    r.position = r.position + r.velocity * mp.dt;
    // Walls are solid: a robot that the potential did not stop stays on the arena's edge.
    r.position.x = std::clamp(r.position.x, -w, w);
    r.position.y = std::clamp(r.position.y, -w, w);
  }
  ++state.step;
}

}  // namespace grf
