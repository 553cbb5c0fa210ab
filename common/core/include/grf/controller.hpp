// A controller maps what one robot senses to its next velocity. It knows nothing of DDS or
// of the world: the same object runs in grf-sim, in grf-agent and on a robot.
#pragma once

#include <cstdint>
#include <memory>

#include "grf/neighbourhood.hpp"
#include "grf/types.hpp"

namespace grf {

struct Scenario;

class VelocityController {
 public:
  virtual ~VelocityController() = default;
  // The next velocity of robot nb.self_id for step nb.step. Deterministic in (seed, nb).
  virtual Vec2 nextVelocity(const Neighbourhood& nb) = 0;
};

// The controller the scenario selects (controller: grf | gradient | global-potential).
std::unique_ptr<VelocityController> makeController(const Scenario& scenario);

// Whether the scenario's controller needs every robot in its neighbourhood (global
// knowledge) rather than those within sensing range.
bool needsGlobalView(const Scenario& scenario);

}  // namespace grf
