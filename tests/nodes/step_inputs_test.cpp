// Which input an agent answers (agent/core/step_inputs.hpp): new steps, the world asking again,
// copies of an input already answered, stale steps, a restarted world.
#include <gtest/gtest.h>

#include "grf/agent/step_inputs.hpp"

namespace grf::agent {
namespace {

TEST(StepInputs, NewStepsAreAnsweredAndOlderOnesAreStale) {
  StepInputs in;
  EXPECT_FALSE(in.lastStep());
  EXPECT_EQ(in.onSensing(0, 0), InputAction::Answer);
  EXPECT_EQ(in.onSensing(1, 0), InputAction::Answer);
  EXPECT_EQ(in.onSensing(5, 0), InputAction::Answer) << "steps may be skipped (real time, loss)";
  EXPECT_EQ(in.lastStep(), 5u);
  EXPECT_EQ(in.onSensing(4, 3), InputAction::Stale);
  EXPECT_EQ(in.lastStep(), 5u);
}

TEST(StepInputs, LaterTransmissionIsAnsweredAgainAndCopiesAreNot) {
  StepInputs in;
  EXPECT_EQ(in.onSensing(7, 0), InputAction::Answer);
  EXPECT_EQ(in.onSensing(7, 0), InputAction::IgnoreCopy);  // a second copy of the first sending
  EXPECT_EQ(in.onSensing(7, 1), InputAction::Repeat);      // the world resent: our answer was lost
  EXPECT_EQ(in.onSensing(7, 1), InputAction::IgnoreCopy);
  EXPECT_EQ(in.onSensing(7, 0), InputAction::IgnoreCopy);  // an old copy, late
  EXPECT_EQ(in.onSensing(7, 2), InputAction::Repeat);
  EXPECT_EQ(in.copiesIgnored(), 3u);
}

TEST(StepInputs, SaturatedTransmissionCounterIsAlwaysAnswered) {
  StepInputs in;
  EXPECT_EQ(in.onSensing(3, 255), InputAction::Answer);
  EXPECT_EQ(in.onSensing(3, 255), InputAction::Repeat);
  EXPECT_EQ(in.onSensing(3, 255), InputAction::Repeat);
}

TEST(StepInputs, PosesRepeatOnEverySameStep) {
  StepInputs in;
  EXPECT_EQ(in.onPose(2), InputAction::Answer);
  EXPECT_EQ(in.onPose(2), InputAction::Repeat);
  EXPECT_EQ(in.onPose(2), InputAction::Repeat);
  EXPECT_EQ(in.onPose(1), InputAction::Stale);
  EXPECT_EQ(in.onPose(3), InputAction::Answer);
}

TEST(StepInputs, RestartedWorldIsAnsweredFromAnEarlierStep) {
  StepInputs in;
  in.onSensing(10, 0);
  EXPECT_EQ(in.onSensing(8, 0), InputAction::Stale);
  in.forget();
  EXPECT_EQ(in.onSensing(8, 0), InputAction::Answer);
}

TEST(StepInputs, ActionsHaveNames) { EXPECT_STREQ(inputActionName(InputAction::IgnoreCopy), "ignore-copy"); }

}  // namespace
}  // namespace grf::agent
