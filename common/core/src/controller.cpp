#include "grf/controller.hpp"

#include "grf/gradient_controller.hpp"
#include "grf/sampler.hpp"
#include "grf/scenario.hpp"

namespace grf {

std::unique_ptr<VelocityController> makeController(const Scenario& s) {
  switch (s.controller) {
    case Controller::Grf:
      return std::make_unique<GrfSampler>(s.model, s.sampler, s.seed);
    case Controller::Gradient:
      return std::make_unique<GradientController>(s.model, s.gradient);
    case Controller::GlobalPotential:
      break;
  }
  throw ScenarioError(s.source + ": controller: global-potential is not available in this build yet");
}

}  // namespace grf
