// Baseline: the minimalist segregation controller of Mitrano et al. (2019), as the published
// code has it (baselines.md section 1; its other readings behind the minimal.* keys). The robot
// senses one ternary reading S: is the nearest robot in a narrow cone ahead absent (0), of its
// group (1) or of another group (2)? Each reading drives one fixed arc of a differential-drive
// robot for one step. The heading is this controller's own state (the world keeps positions
// only), so a robot needs its own controller (controllerKeepsState).
#pragma once

#include <cstdint>

#include "grf/controller.hpp"
#include "grf/params.hpp"

namespace grf {

enum class MinimalReading : std::uint8_t { Nothing = 0, Kin = 1, NonKin = 2 };

class MinimalController final : public VelocityController {
 public:
  MinimalController(const ModelParams& model, const MinimalParams& params);
  // The velocity whose Euler step over dt lands on the end of the reading's arc: the exact
  // rotation about the instantaneous centre of curvature, not a step along the heading.
  Vec2 nextVelocity(const Neighbourhood& nb) override;

  // The reading of a robot heading `heading` (rad, world frame) among nb's neighbours.
  MinimalReading read(const Neighbourhood& nb, double heading) const;
  // The heading the next step starts from (after the first call; before it, the initial one
  // is not known yet).
  double heading() const { return heading_; }
  // The reading of the last call (Nothing before the first).
  MinimalReading lastReading() const { return last_reading_; }

 private:
  ModelParams model_;
  MinimalParams params_;
  bool started_ = false;
  double heading_ = 0.0;
  MinimalReading last_reading_ = MinimalReading::Nothing;
};

}  // namespace grf
