#include "grf/agent/step_inputs.hpp"

namespace grf::agent {

const char* inputActionName(InputAction a) {
  switch (a) {
    case InputAction::Answer: return "answer";
    case InputAction::Repeat: return "repeat";
    case InputAction::IgnoreCopy: return "ignore-copy";
    case InputAction::Stale: return "stale";
  }
  return "?";
}

InputAction StepInputs::onSensing(std::uint64_t step, std::uint8_t transmission) {
  if (last_step_ && step == *last_step_) {
    if (transmission > last_transmission_ || transmission == 255) {
      last_transmission_ = transmission;
      return InputAction::Repeat;
    }
    ++copies_ignored_;
    return InputAction::IgnoreCopy;
  }
  if (last_step_ && step < *last_step_) return InputAction::Stale;
  last_step_ = step;
  last_transmission_ = transmission;
  return InputAction::Answer;
}

InputAction StepInputs::onPose(std::uint64_t step) {
  if (last_step_ && step == *last_step_) return InputAction::Repeat;
  if (last_step_ && step < *last_step_) return InputAction::Stale;
  last_step_ = step;
  return InputAction::Answer;
}

}  // namespace grf::agent
