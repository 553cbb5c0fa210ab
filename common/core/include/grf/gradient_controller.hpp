// Baseline: deterministic gradient descent on the GRF energy (experiments.md). The velocity
// moves against the energy's gradient with respect to the velocity, then is speed-limited.
#pragma once

#include "grf/controller.hpp"
#include "grf/energy.hpp"
#include "grf/params.hpp"

namespace grf {

class GradientController final : public VelocityController {
 public:
  GradientController(const ModelParams& model, const GradientParams& params);
  Vec2 nextVelocity(const Neighbourhood& nb) override;

 private:
  GradientParams params_;
  EnergyModel energy_;
};

}  // namespace grf
