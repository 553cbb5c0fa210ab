#include "grf/controller.hpp"

#include "grf/global_potential_controller.hpp"
#include "grf/gradient_controller.hpp"
#include "grf/sampler.hpp"
#include "grf/scenario.hpp"

namespace grf {

std::unique_ptr<VelocityController> makeController(const Scenario& s) {
  switch (s.controller) {
    case Controller::Grf: return std::make_unique<GrfSampler>(s.model, s.sampler, s.seed);
    case Controller::Gradient: return std::make_unique<GradientController>(s.model, s.gradient);
    case Controller::GlobalPotential: return std::make_unique<GlobalPotentialController>(s.model, s.global_potential);
  }
  throw ScenarioError(s.source + ": controller: unknown controller");
}

bool needsGlobalView(const Scenario& s) { return s.controller == Controller::GlobalPotential; }

}  // namespace grf
