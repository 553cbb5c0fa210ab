#pragma once
// Which frames the monitor records from the grf/swarm samples it receives. No DDS here: the
// monitor's shell validates a sample and asks what to do with it.
//  - A new step is recorded. Steps the world published but that never came (real time, loss)
//    are given up: each is recorded from every robot's last pose, marked stale, so a lossy run
//    is still a run with metrics for every step.
//  - A step already recorded, sent again, means the world is missing our metrics of it
//    (lock-step repair), or a restarted world goes over steps already recorded: our latest
//    metrics answer both, published again.
//  - The same transmission of the last step again is one more copy of a sample already
//    answered (the world sends several on a lossy link): not answered again; a saturated
//    transmission counter (255) always is.

#include <cstdint>

namespace grf::monitor {

struct FrameDecision {
  enum class Kind {
    Record,      ///< record the sample's step, after the given-up steps
    Republish,   ///< publish the latest metrics again
    IgnoreCopy,  ///< nothing to do
  };
  Kind kind = Kind::Record;
  /// Record: steps [given_up_from, given_up_to) never came: recorded from the last poses, stale.
  std::uint64_t given_up_from = 0, given_up_to = 0;
  std::uint64_t givenUp() const { return given_up_to - given_up_from; }
};

class FrameAssembler {
 public:
  /// A valid grf/swarm sample of `step`, transmission `transmission`.
  FrameDecision onSwarm(std::uint64_t step, std::uint8_t transmission);

  /// Steps recorded (given up ones included).
  std::uint64_t recorded() const { return recorded_; }
  bool any() const { return recorded_ > 0; }
  /// The last step recorded (0 before any).
  std::uint64_t lastStep() const { return last_step_; }
  std::uint64_t givenUp() const { return given_up_; }
  std::uint64_t republished() const { return republished_; }

 private:
  std::uint64_t recorded_ = 0;
  std::uint64_t last_step_ = 0;
  std::uint8_t last_transmission_ = 0;  // of the sample of last_step_ answered last
  std::uint64_t given_up_ = 0;
  std::uint64_t republished_ = 0;
};

}  // namespace grf::monitor
