// Baseline: deterministic gradient descent (experiments.md), no sampling. Two readings of "the
// same energy", chosen by gradient.energy:
//  - potential (default): the classic potential-field method. The robot moves against the
//    gradient of the pair and obstacle potentials U at its position, u = -gain grad_p U(p).
//    Where it senses nothing the gradient is zero and it stays (the local minima the paper
//    names: a robot with no group mate in range never finds its group).
//  - full: descends the whole GRF energy E(u) in velocity space from the current velocity,
//    u = v - gain grad_u E(v), drive to full speed and consensus included.
// Both are speed-limited like the sampler's output.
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
