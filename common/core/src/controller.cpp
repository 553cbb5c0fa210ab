#include "grf/controller.hpp"

#include "grf/global_potential_controller.hpp"
#include "grf/gradient_controller.hpp"
#include "grf/minimal_controller.hpp"
#include "grf/orca_safety.hpp"
#include "grf/pso_controller.hpp"
#include "grf/sampler.hpp"
#include "grf/scenario.hpp"

namespace grf {

namespace {

std::unique_ptr<VelocityController> makeChosenController(const Scenario& s) {
  switch (s.controller) {
    case Controller::Grf: return std::make_unique<GrfSampler>(s.model, s.sampler, s.seed);
    case Controller::Gradient: return std::make_unique<GradientController>(s.model, s.gradient);
    case Controller::GlobalPotential: return std::make_unique<GlobalPotentialController>(s.model, s.global_potential);
    case Controller::Minimal: return std::make_unique<MinimalController>(s.model, s.minimal);
    case Controller::PsoOrca: return std::make_unique<PsoController>(s.model, s.orca, s.pso, s.groupCount(), s.seed);
  }
  throw ScenarioError(s.source + ": controller: unknown controller");
}

}  // namespace

std::unique_ptr<VelocityController> makeController(const Scenario& s) {
  std::unique_ptr<VelocityController> chosen = makeChosenController(s);
  // pso-orca has ORCA built in (the published method): once, whatever safety says.
  if (s.safety == Safety::Orca || s.controller == Controller::PsoOrca) {
    return std::make_unique<OrcaSafety>(std::move(chosen), s.model, s.orca);
  }
  return chosen;
}

bool needsGlobalView(const Scenario& s) {
  return s.controller == Controller::GlobalPotential ||
         (s.controller == Controller::Minimal && s.minimal.range == MinimalRange::Unlimited);
}

bool controllerKeepsState(const Scenario& s) {
  return s.controller == Controller::Minimal || s.controller == Controller::PsoOrca ||
         (s.controller == Controller::Grf && s.sampler.proposal == ProposalDraws::Adaptive);
}

bool controllerSendsMessages(const Scenario& s) { return s.controller == Controller::PsoOrca; }

std::size_t maxControllerMessage(const Scenario& s) {
  return s.controller == Controller::PsoOrca ? psoMessageSize(s.groupCount()) : 0;
}

void checkDistributedController(const Scenario& s) {
  if (s.controller == Controller::PsoOrca && s.pso.update == PsoUpdate::Sequential) {
    throw ScenarioError((s.pso.update_location.empty() ? s.source : s.pso.update_location) +
                        ": pso.update: sequential runs only in grf-sim (an agent sees the neighbours' messages of "
                        "the previous step): use pso.update: synchronous for a distributed run");
  }
}

}  // namespace grf
