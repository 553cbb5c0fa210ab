#pragma once
// Which input an agent answers. No DDS here: the agent's shell validates a sample first
// (dds/validate.hpp) and asks what to do with it. An input of a new step is answered; one of
// the step answered last is the world asking again (it lost the command: the same command is
// sent again, not recomputed) or one more copy of an input already answered (a lossy link gets
// several); an older one is stale.

#include <cstdint>
#include <optional>

namespace grf::agent {

enum class InputAction {
  Answer,      ///< a new step: run the controller, publish the command
  Repeat,      ///< the step answered last, asked again: send the same command again
  IgnoreCopy,  ///< the same transmission again: a copy of an input already answered
  Stale,       ///< older than the step answered last: dropped (and counted)
};

const char* inputActionName(InputAction a);

class StepInputs {
 public:
  /// A Sensing sample of `step`, transmission `transmission` of the world's sending of it.
  /// A later transmission of the step answered last is answered again; a saturated counter
  /// (255) always is.
  InputAction onSensing(std::uint64_t step, std::uint8_t transmission);
  /// An own pose of `step` (peer mode: poses carry no transmission, so every repeat is answered).
  InputAction onPose(std::uint64_t step);

  /// The step answered last (none before the first).
  std::optional<std::uint64_t> lastStep() const { return last_step_; }
  /// A restarted world may resume from an earlier step: every step is answered again (the
  /// controller is a function of the step's inputs, so the answers are the same).
  void forget() { last_step_.reset(); }
  /// Inputs dropped as copies of inputs already answered.
  std::uint64_t copiesIgnored() const { return copies_ignored_; }

 private:
  std::optional<std::uint64_t> last_step_;
  std::uint8_t last_transmission_ = 0;  // of last_step_'s input answered last
  std::uint64_t copies_ignored_ = 0;
};

}  // namespace grf::agent
