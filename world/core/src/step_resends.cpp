#include "grf/world/step_resends.hpp"

#include <algorithm>

namespace grf::world {

namespace {
double seconds(StepResends::Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

void StepResends::begin(Clock::time_point sent) {
  sent_ = previous_send_ = last_answer_ = last_original_ = sent;
  longest_silence_ = Clock::duration::zero();
  resends_ = 0;
}

// The answers to first transmissions are unambiguous round trips even in a step with resends
// (as TCP's timestamps are): the timer learns the flow of first answers from them, resends or
// not, so it never starves (Karn's rule alone left 150 agents on 2 cores without a single clean
// step to learn from).
void StepResends::noteAnswer(Clock::time_point now, bool first_transmission) {
  last_answer_ = now;
  if (!first_transmission) return;
  longest_silence_ = std::max(longest_silence_, now - std::max(sent_, last_original_));
  last_original_ = now;
}

StepResends::Clock::time_point StepResends::due() const {
  const Clock::time_point reference = std::max(previous_send_, last_answer_);
  return reference + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(timer_.dueAfter(resends_, seconds(reference - previous_send_))));
}

void StepResends::resent(Clock::time_point now) {
  ++resends_;
  previous_send_ = now;
}

// Answers that came before a first resend alone (without the echo) made a feedback loop: an
// early resend cut the sample short, which made the next resend earlier, down to the floor
// (measured). So the flow of first answers it is.
void StepResends::learn() {
  if (last_original_ > sent_) timer_.addStep(seconds(last_original_ - sent_), seconds(longest_silence_));
}

}  // namespace grf::world
