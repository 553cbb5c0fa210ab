// The lock-step resend schedule of one step (world/core/step_resends.hpp), on a made-up clock.
#include <gtest/gtest.h>

#include "grf/world/step_resends.hpp"

namespace grf::world {
namespace {

using namespace std::chrono_literals;
using Clock = StepResends::Clock;

ResendTimerSettings settings() {
  ResendTimerSettings s;
  s.initial_s = 0.010;
  s.min_timeout_s = 0.001;
  s.max_timeout_s = 0.5;
  return s;
}

TEST(StepResends, FirstResendIsDueAfterTheInitialTimeout) {
  StepResends r(settings());
  const auto t0 = Clock::time_point{} + 1s;
  r.begin(t0);
  EXPECT_EQ(r.resends(), 0);
  const auto due = r.due();
  EXPECT_GT(due, t0);
  EXPECT_LE(due, t0 + 11ms);
}

TEST(StepResends, AnswersNeverPostponeTheRoundTripBound) {
  StepResends r(settings());
  const auto t0 = Clock::time_point{} + 1s;
  r.begin(t0);
  const auto before = r.due();
  r.noteAnswer(t0 + 5ms, true);
  r.noteAnswer(t0 + 9ms, true);
  EXPECT_EQ(r.due(), before) << "the round trip counts from the send, whatever answers came since";
}

TEST(StepResends, ResendsAreCountedAndRestartTheSchedule) {
  StepResends r(settings());
  const auto t0 = Clock::time_point{} + 1s;
  r.begin(t0);
  const auto first = r.due();
  r.resent(first);
  EXPECT_EQ(r.resends(), 1);
  EXPECT_GT(r.due(), first);
  r.begin(t0 + 1s);
  EXPECT_EQ(r.resends(), 0) << "a new step starts a new count";
}

TEST(StepResends, LearnsOnlyFromAnswersToFirstTransmissions) {
  StepResends r(settings());
  const auto t0 = Clock::time_point{} + 1s;
  r.begin(t0);
  r.noteAnswer(t0 + 3ms, false);  // an answer to a resend: ambiguous, not a sample
  r.learn();
  EXPECT_EQ(r.timer().samples(), 0u);
  r.begin(t0 + 1s);
  r.noteAnswer(t0 + 1s + 2ms, true);
  r.noteAnswer(t0 + 1s + 3ms, true);
  r.learn();
  EXPECT_EQ(r.timer().samples(), 1u);
  EXPECT_NEAR(r.timer().smoothedRoundTrip(), 0.003, 1e-9);
}

}  // namespace
}  // namespace grf::world
