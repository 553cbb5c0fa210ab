// Which frames the monitor records (monitor/core/frame_assembler.hpp): new steps, frames given
// up, repeats the world asks for, copies of a sample already answered, a late joiner.
#include <gtest/gtest.h>

#include "grf/monitor/frame_assembler.hpp"

namespace grf::monitor {
namespace {

using Kind = FrameDecision::Kind;

TEST(FrameAssembler, EveryNewStepIsRecorded) {
  FrameAssembler f;
  EXPECT_FALSE(f.any());
  for (std::uint64_t t = 0; t < 3; ++t) {
    const FrameDecision d = f.onSwarm(t, 0);
    EXPECT_EQ(d.kind, Kind::Record);
    EXPECT_EQ(d.givenUp(), 0u);
  }
  EXPECT_EQ(f.recorded(), 3u);
  EXPECT_EQ(f.lastStep(), 2u);
}

TEST(FrameAssembler, LateJoinerStartsWhereItJoinsWithoutGivingUpEarlierSteps) {
  FrameAssembler f;
  const FrameDecision d = f.onSwarm(500, 0);
  EXPECT_EQ(d.kind, Kind::Record);
  EXPECT_EQ(d.givenUp(), 0u) << "steps before the first one seen were never ours to record";
  EXPECT_EQ(f.recorded(), 1u);
}

TEST(FrameAssembler, StepsThatNeverCameAreGivenUp) {
  FrameAssembler f;
  f.onSwarm(0, 0);
  f.onSwarm(1, 0);
  const FrameDecision d = f.onSwarm(5, 0);
  EXPECT_EQ(d.kind, Kind::Record);
  EXPECT_EQ(d.given_up_from, 2u);
  EXPECT_EQ(d.given_up_to, 5u);
  EXPECT_EQ(f.givenUp(), 3u);
  EXPECT_EQ(f.recorded(), 6u) << "given-up frames are recorded too (stale)";
  EXPECT_EQ(f.lastStep(), 5u);
}

TEST(FrameAssembler, ResentStepIsAnsweredAgainAndCopiesAreNot) {
  FrameAssembler f;
  f.onSwarm(0, 0);
  f.onSwarm(1, 0);
  EXPECT_EQ(f.onSwarm(1, 0).kind, Kind::IgnoreCopy);  // a second copy of the first sending
  EXPECT_EQ(f.onSwarm(1, 1).kind, Kind::Republish);   // the world lost our metrics of step 1
  EXPECT_EQ(f.onSwarm(1, 1).kind, Kind::IgnoreCopy);
  EXPECT_EQ(f.onSwarm(1, 255).kind, Kind::Republish);
  EXPECT_EQ(f.onSwarm(1, 255).kind, Kind::Republish) << "a saturated counter is always answered";
  EXPECT_EQ(f.onSwarm(0, 0).kind, Kind::Republish) << "a restarted world goes over an earlier step";
  EXPECT_EQ(f.republished(), 4u);
  EXPECT_EQ(f.recorded(), 2u);
}

}  // namespace
}  // namespace grf::monitor
