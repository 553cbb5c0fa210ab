// The monitor's frames of onboard agents (monitor/core/state_frames.hpp): recording starts once
// every robot was heard, a frame per step in order, complete or given up after the lag with the
// missing robots' earlier states marked stale, late states, and long silences skipped.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "grf/monitor/state_frames.hpp"

namespace grf::monitor {
namespace {

RobotState at(std::uint32_t id, double x) {
  RobotState r;
  r.id = id;
  r.group = id % 2;
  r.position = {x, 0.5 * x};
  r.velocity = {0.01 * x, 0.0};
  return r;
}

StateFramesSettings settings(std::uint32_t robots) { return {robots, 2, 50}; }

TEST(StateFrames, NothingUntilEveryRobotWasHeard) {
  StateFrames f(settings(3));
  SwarmState out;
  std::vector<bool> stale;
  EXPECT_EQ(f.unheard(), (std::vector<std::uint32_t>{0, 1, 2}));
  f.onState(0, 100, at(0, 1.0));
  f.onState(2, 100, at(2, 3.0));
  for (std::uint64_t t = 101; t < 110; ++t) f.onState(0, t, at(0, 1.0));
  EXPECT_FALSE(f.next(out, stale));
  EXPECT_FALSE(f.started());
  EXPECT_EQ(f.unheard(), (std::vector<std::uint32_t>{1}));
  f.onState(1, 109, at(1, 2.0));
  f.onState(2, 109, at(2, 3.0));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(*f.firstStep(), 107u) << "the newest step less the lag";
  EXPECT_EQ(out.step, 107u);
  EXPECT_EQ(stale, (std::vector<bool>{false, true, true}));
  EXPECT_EQ(out.robots[1].position.x, 2.0) << "heard only later: its earliest state";
  EXPECT_EQ(out.robots[2].position.x, 3.0) << "its state of step 100";
}

TEST(StateFrames, CompleteFramesInStepOrderWithEachRobotsOwnState) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 10u) << "not before the oldest state";
  EXPECT_FALSE(f.next(out, stale)) << "step 11: nobody yet";
  f.onState(1, 11, at(1, 2.1));
  EXPECT_FALSE(f.next(out, stale)) << "robot 0's state of step 11 is still to come";
  f.onState(0, 11, at(0, 1.1));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 11u);
  EXPECT_EQ(stale, (std::vector<bool>{false, false}));
  EXPECT_EQ(out.robots[0].position.x, 1.1);
  EXPECT_EQ(out.robots[1].position.x, 2.1);
  EXPECT_EQ(out.robots[1].velocity.x, 0.01 * 2.1);
  EXPECT_EQ(out.robots.size(), 2u);
  EXPECT_EQ(f.counters().frames, 2u);
  EXPECT_EQ(f.counters().complete, 2u);
}

TEST(StateFrames, AMissingStateIsGivenUpAfterTheLagAndFilledStale) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  f.onState(0, 11, at(0, 1.1));  // robot 1's state of step 11 is lost
  EXPECT_FALSE(f.next(out, stale));
  f.onState(0, 12, at(0, 1.2));
  EXPECT_FALSE(f.next(out, stale)) << "within the lag";
  f.onState(0, 13, at(0, 1.3));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 11u);
  EXPECT_EQ(stale, (std::vector<bool>{false, true}));
  EXPECT_EQ(out.robots[1].position.x, 2.0) << "its state of step 10";
  f.onState(1, 12, at(1, 2.2));
  ASSERT_TRUE(f.next(out, stale)) << "every robot gave step 12";
  EXPECT_EQ(out.step, 12u);
  EXPECT_EQ(stale, (std::vector<bool>{false, false}));
  EXPECT_EQ(f.counters().stale_poses, 1u);
  EXPECT_EQ(f.counters().complete, 2u);
}

TEST(StateFrames, ARobotThatMovedOnDoesNotHoldAFrameBack) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  f.onState(0, 11, at(0, 1.1));
  f.onState(1, 12, at(1, 2.2));  // its step 11 was lost, step 12 came
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 11u);
  EXPECT_EQ(stale, (std::vector<bool>{false, true}));
  EXPECT_EQ(out.robots[1].position.x, 2.0) << "not its later state";
  EXPECT_FALSE(f.next(out, stale)) << "step 12: robot 0 to come";
}

TEST(StateFrames, LateStatesOnlyUpdateTheRobotsLatest) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  f.onState(0, 11, at(0, 1.1));
  f.onState(0, 12, at(0, 1.2));
  f.onState(0, 13, at(0, 1.3));
  ASSERT_TRUE(f.next(out, stale));  // 11, robot 1 stale
  f.onState(1, 11, at(1, 2.1));     // late: step 11 is recorded
  EXPECT_EQ(f.counters().late, 1u);
  EXPECT_FALSE(f.next(out, stale)) << "step 12: robot 1 has nothing of it or later, and 13 is within the lag";
  f.onState(0, 14, at(0, 1.4));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 12u);
  EXPECT_TRUE(stale[1]);
  EXPECT_EQ(out.robots[1].position.x, 2.1) << "the late state is its latest";
}

TEST(StateFrames, AStepNobodySpokeAtIsAStaleFrame) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  f.onState(0, 12, at(0, 1.2));
  f.onState(1, 12, at(1, 2.2));
  ASSERT_TRUE(f.next(out, stale)) << "step 11: every robot moved on";
  EXPECT_EQ(out.step, 11u);
  EXPECT_EQ(stale, (std::vector<bool>{true, true}));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 12u);
  EXPECT_EQ(stale, (std::vector<bool>{false, false}));
}

TEST(StateFrames, ALongSilenceIsSkippedNotFilled) {
  StateFrames f(settings(2));
  SwarmState out;
  std::vector<bool> stale;
  f.onState(0, 10, at(0, 1.0));
  f.onState(1, 10, at(1, 2.0));
  ASSERT_TRUE(f.next(out, stale));
  f.onState(0, 1000, at(0, 1.5));  // the swarm was stopped, then started again
  f.onState(1, 1000, at(1, 2.5));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 998u) << "the newest step less the lag";
  EXPECT_EQ(stale, (std::vector<bool>{true, true}));
  EXPECT_EQ(f.counters().skipped_steps, 998u - 11u);
  ASSERT_TRUE(f.next(out, stale));
  ASSERT_TRUE(f.next(out, stale));
  EXPECT_EQ(out.step, 1000u);
  EXPECT_EQ(stale, (std::vector<bool>{false, false}));
  EXPECT_FALSE(f.next(out, stale));
  EXPECT_EQ(f.counters().frames, 4u);
}

}  // namespace
}  // namespace grf::monitor
