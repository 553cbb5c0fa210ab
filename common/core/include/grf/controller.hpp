// A controller maps what one robot senses to its next velocity. It knows nothing of DDS or
// of the world: the same object runs in grf-sim, in grf-agent and on a robot.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "grf/neighbourhood.hpp"
#include "grf/types.hpp"

namespace grf {

struct Scenario;

class VelocityController {
 public:
  virtual ~VelocityController() = default;
  // The next velocity of robot nb.self_id for step nb.step. Deterministic in (seed, nb), and
  // for a controller that keeps state (controllerKeepsState) in its robot's earlier inputs.
  virtual Vec2 nextVelocity(const Neighbourhood& nb) = 0;
  // What the controller tells its neighbours after its last nextVelocity (gossip: pso-orca);
  // they receive it in their Neighbour::message at the next step. Empty for most controllers.
  virtual std::span<const double> message() const { return {}; }
};

// The controller the scenario selects (controller: grf | gradient | global-potential | minimal |
// pso-orca), behind ORCA when the scenario's safety is orca (pso-orca: always).
std::unique_ptr<VelocityController> makeController(const Scenario& scenario);

// Whether the scenario's controller needs every robot in its neighbourhood (global
// knowledge) rather than those within sensing range.
bool needsGlobalView(const Scenario& scenario);

// Whether the scenario's controller keeps state of its robot from step to step (the minimal
// baseline's heading): then every robot needs a controller of its own, which sees that robot
// only, once per step, in step order. The others are pure functions of (seed, nb) and may be
// shared between robots (grf-sim: one per worker thread).
bool controllerKeepsState(const Scenario& scenario);

// Whether the scenario's controller publishes a message for its neighbours (message()), and the
// most doubles it holds (0: none).
bool controllerSendsMessages(const Scenario& scenario);
std::size_t maxControllerMessage(const Scenario& scenario);

// Throws ScenarioError (naming where the value came from) for what only grf-sim can run:
// pso.update: sequential. grf-launch, grf-world and grf-agent call it.
void checkDistributedController(const Scenario& scenario);

}  // namespace grf
