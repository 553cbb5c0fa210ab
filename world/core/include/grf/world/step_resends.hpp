#pragma once
// When the lock-step world sends a step's inputs again (the schedule of ResendTimer, applied to
// one step at a time). No DDS, no clock of its own: the world's shell tells it when the inputs
// went out, when awaited answers came and when it resent, and asks when the next resend is due.

#include <chrono>

#include "grf/resend_timer.hpp"

namespace grf::world {

class StepResends {
 public:
  using Clock = std::chrono::steady_clock;

  explicit StepResends(const ResendTimerSettings& settings) : timer_(settings) {}

  /// The inputs of a step went out at `sent`.
  void begin(Clock::time_point sent);
  /// An awaited answer of the step came at `now`; `first_transmission`: it answers the step's
  /// first sending of that robot's input.
  void noteAnswer(Clock::time_point now, bool first_transmission);
  /// When the next resend is due.
  Clock::time_point due() const;
  /// The step's missing inputs were sent again at `now`.
  void resent(Clock::time_point now);
  /// The step is complete: the timer learns from its first answers (if any came).
  void learn();

  int resends() const { return resends_; }
  const ResendTimer& timer() const { return timer_; }

 private:
  ResendTimer timer_;
  // The step being waited for: when its inputs went out, when they were last sent again, its
  // last awaited answer, its last answer to a first transmission, the longest silence between
  // those, and how many resends it took.
  Clock::time_point sent_{}, previous_send_{}, last_answer_{}, last_original_{};
  Clock::duration longest_silence_{};
  int resends_ = 0;
};

}  // namespace grf::world
