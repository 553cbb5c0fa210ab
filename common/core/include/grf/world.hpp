// World-side kinematics shared by grf-sim and grf-world: the initial state and the step update.
#pragma once

#include <vector>

#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf {

// Initial state of a scenario for its seed (grf-model.md, "Initial state").
SwarmState initialState(const Scenario& scenario);

// Holonomic integration: v_i = commands[i] (speed-limited), q_i += v_i dt, then the world's
// physics (scenario.world): clamped inside the arena unless the walls are open, and pushed out
// of contact in index order if world.contact says so; then step += 1.
void integrate(SwarmState& state, const std::vector<Vec2>& commands, const Scenario& scenario);

}  // namespace grf
