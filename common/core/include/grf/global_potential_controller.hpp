// Baseline: a global differential potential in the manner of Santos et al. (2020)
// (experiments.md). Every robot sees every other robot (global knowledge): group mates pull
// or push it towards an equilibrium distance, other groups push it away inside a larger
// one, walls push it away, and its velocity is damped. Deterministic.
#pragma once

#include "grf/controller.hpp"
#include "grf/obstacles.hpp"
#include "grf/params.hpp"

namespace grf {

class GlobalPotentialController final : public VelocityController {
 public:
  GlobalPotentialController(const ModelParams& model, const GlobalPotentialParams& params);
  // nb must hold every other robot (a global view), not only those in sensing range.
  Vec2 nextVelocity(const Neighbourhood& nb) override;

 private:
  ModelParams model_;
  GlobalPotentialParams params_;
  PreparedObstacles obstacles_;
};

}  // namespace grf
