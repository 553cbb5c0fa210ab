// The bridge's safety stops (grf/world/bridge_safety.hpp) and its view of the robots' poses
// (grf/world/pose_tracker.hpp): each stop begins and ends as an event, is counted once, and a
// robot stopped at the arena's edge or near another robot may still move out of trouble.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "grf/world/bridge_safety.hpp"
#include "grf/world/pose_tracker.hpp"

namespace grf::world {
namespace {

using Clock = PoseTracker::Clock;
using std::chrono::milliseconds;

SafetySettings settings(std::uint32_t n) { return SafetySettings{n, 1.0, 0.1}; }

// Three robots well apart, all fine.
std::vector<RobotCheck> apart() {
  return {{{-0.5, 0.0}, true, false}, {{0.0, 0.0}, true, false}, {{0.5, 0.0}, true, false}};
}

TEST(BridgeSafety, NothingStopsWhenAllIsWell) {
  BridgeSafety s(settings(3));
  std::vector<Vec2> cmd{{0.05, 0.0}, {0.0, 0.05}, {-0.05, 0.0}};
  const auto before = cmd;
  std::vector<SafetyEvent> ev;
  s.apply(apart(), cmd, ev);
  EXPECT_TRUE(ev.empty());
  EXPECT_EQ(cmd[0].x, before[0].x);
  EXPECT_EQ(cmd[1].y, before[1].y);
  EXPECT_EQ(s.counters().stopped_robot_ticks, 0u);
}

TEST(BridgeSafety, StalePoseStopsUntilPosesReturnCountedOnce) {
  BridgeSafety s(settings(3));
  auto robots = apart();
  robots[1].pose_fresh = false;
  std::vector<SafetyEvent> ev;
  for (int tick = 0; tick < 3; ++tick) {
    std::vector<Vec2> cmd{{0.05, 0.0}, {0.05, 0.05}, {0.0, 0.0}};
    s.apply(robots, cmd, ev);
    EXPECT_EQ(cmd[1].x, 0.0);
    EXPECT_EQ(cmd[1].y, 0.0);
    EXPECT_EQ(cmd[0].x, 0.05);
  }
  ASSERT_EQ(ev.size(), 1u);  // began once, not every tick
  EXPECT_EQ(ev[0].robot, 1u);
  EXPECT_EQ(ev[0].reason, StopReason::StalePose);
  EXPECT_TRUE(ev[0].began);
  EXPECT_EQ(s.counters().stale_pose_stops, 1u);
  EXPECT_EQ(s.counters().stopped_robot_ticks, 3u);
  robots[1].pose_fresh = true;
  std::vector<Vec2> cmd{{0.0, 0.0}, {0.05, 0.05}, {0.0, 0.0}};
  s.apply(robots, cmd, ev);
  EXPECT_EQ(cmd[1].x, 0.05);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_FALSE(ev[1].began);
  EXPECT_EQ(ev[1].reason, StopReason::StalePose);
  EXPECT_EQ(s.state(1), StopReason::None);
}

TEST(BridgeSafety, SilentAgentStops) {
  BridgeSafety s(settings(3));
  auto robots = apart();
  robots[2].agent_silent = true;
  std::vector<Vec2> cmd{{0.0, 0.0}, {0.0, 0.0}, {0.03, 0.0}};
  std::vector<SafetyEvent> ev;
  s.apply(robots, cmd, ev);
  EXPECT_EQ(cmd[2].x, 0.0);
  EXPECT_EQ(s.counters().silent_agent_stops, 1u);
  EXPECT_EQ(s.state(2), StopReason::SilentAgent);
}

TEST(BridgeSafety, OutsideTheArenaStopsUnlessHeadingBackIn) {
  BridgeSafety s(settings(1));
  std::vector<RobotCheck> r{{{1.05, 0.2}, true, false}};
  std::vector<SafetyEvent> ev;
  std::vector<Vec2> out{{0.02, 0.01}};
  s.apply(r, out, ev);
  EXPECT_EQ(out[0].x, 0.0);
  EXPECT_EQ(out[0].y, 0.0);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, StopReason::Arena);
  EXPECT_NE(ev[0].detail.find("1.050"), std::string::npos) << ev[0].detail;
  std::vector<Vec2> along{{0.0, 0.05}};  // along the wall, still outside: stays stopped
  s.apply(r, along, ev);
  EXPECT_EQ(along[0].y, 0.0);
  std::vector<Vec2> back{{-0.03, 0.02}};  // back in: allowed, the stop ends
  s.apply(r, back, ev);
  EXPECT_EQ(back[0].x, -0.03);
  EXPECT_EQ(s.state(0), StopReason::None);
  EXPECT_EQ(s.counters().arena_stops, 1u);
  // A corner: both axes outside, back in on one of them only is still outward on the other.
  std::vector<RobotCheck> corner{{{-1.1, -1.1}, true, false}};
  std::vector<Vec2> half{{0.02, -0.01}};
  s.apply(corner, half, ev);
  EXPECT_EQ(half[0].x, 0.0);
  EXPECT_EQ(s.counters().arena_stops, 2u);
}

TEST(BridgeSafety, TooCloseStopsOnlyACommandThatApproaches) {
  BridgeSafety s(settings(3));
  std::vector<RobotCheck> r{{{0.0, 0.0}, true, false}, {{0.08, 0.0}, true, false}, {{0.5, 0.5}, true, false}};
  std::vector<SafetyEvent> ev;
  // 0 drives towards 1; 1 drives away from 0: only 0 is stopped.
  std::vector<Vec2> cmd{{0.05, 0.0}, {0.05, 0.0}, {0.0, 0.05}};
  s.apply(r, cmd, ev);
  EXPECT_EQ(cmd[0].x, 0.0);
  EXPECT_EQ(cmd[1].x, 0.05);
  EXPECT_EQ(cmd[2].y, 0.05);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].robot, 0u);
  EXPECT_EQ(ev[0].reason, StopReason::Proximity);
  EXPECT_NE(ev[0].detail.find("robot 1"), std::string::npos) << ev[0].detail;
  // Standing still near another robot is not a stop (it brings nobody closer).
  std::vector<Vec2> still{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  s.apply(r, still, ev);
  EXPECT_EQ(s.state(0), StopReason::None);
  EXPECT_EQ(s.state(1), StopReason::None);
  // 0 drives towards 1 again, then sideways and back: stopped, then moving.
  std::vector<Vec2> again{{0.05, 0.01}, {0.0, 0.0}, {0.0, 0.0}};
  s.apply(r, again, ev);
  EXPECT_EQ(again[0].x, 0.0);
  std::vector<Vec2> away{{-0.04, 0.01}, {0.0, 0.0}, {0.0, 0.0}};
  s.apply(r, away, ev);
  EXPECT_EQ(away[0].x, -0.04);
  EXPECT_EQ(s.state(0), StopReason::None);
  EXPECT_EQ(s.counters().proximity_stops, 2u);  // robot 0, twice
}

TEST(BridgeSafety, StalePoseComesBeforeTheOtherReasons) {
  BridgeSafety s(settings(2));
  std::vector<RobotCheck> r{{{2.0, 0.0}, false, true}, {{2.05, 0.0}, true, false}};
  std::vector<Vec2> cmd{{0.1, 0.0}, {0.1, 0.0}};
  std::vector<SafetyEvent> ev;
  s.apply(r, cmd, ev);
  EXPECT_EQ(s.state(0), StopReason::StalePose);
  EXPECT_EQ(s.state(1), StopReason::Arena);
}

TEST(PoseTracker, FreshWithinTheTimeoutAndInOrderOnly) {
  PoseTracker t(2, 0.3);
  const auto t0 = Clock::now();
  EXPECT_FALSE(t.fresh(0, t0));
  std::vector<std::uint32_t> missing;
  EXPECT_FALSE(t.allSeen(&missing));
  EXPECT_EQ(missing, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(t.onPose(0, Pose2{{0.1, 0.2}, 0.5}, 1000, t0), PoseVerdict::Accepted);
  EXPECT_TRUE(t.fresh(0, t0 + milliseconds(300)));
  EXPECT_FALSE(t.fresh(0, t0 + milliseconds(301)));
  // An older or repeated stamp is dropped and counted; the pose stays.
  EXPECT_EQ(t.onPose(0, Pose2{{9.0, 9.0}, 0.0}, 1000, t0 + milliseconds(10)), PoseVerdict::OutOfOrder);
  EXPECT_EQ(t.onPose(0, Pose2{{9.0, 9.0}, 0.0}, 999, t0 + milliseconds(10)), PoseVerdict::OutOfOrder);
  EXPECT_EQ(t.pose(0).position.x, 0.1);
  EXPECT_EQ(t.counters().out_of_order, 2u);
  EXPECT_EQ(t.onPose(0, Pose2{{0.2, 0.2}, 0.5}, 2000, t0 + milliseconds(400)), PoseVerdict::Accepted);
  EXPECT_TRUE(t.fresh(0, t0 + milliseconds(600)));
  EXPECT_EQ(t.onPose(1, Pose2{}, 5, t0), PoseVerdict::Accepted);
  EXPECT_TRUE(t.allSeen());
  EXPECT_EQ(t.counters().accepted, 3u);
}

TEST(PoseTracker, AStaleRobotFollowsASourceWhoseClockWentBack) {
  PoseTracker t(1, 0.3);
  const auto t0 = Clock::now();
  // One sample stamped far in the future (a bad clock), then the real source's.
  EXPECT_EQ(t.onPose(0, Pose2{{0.5, 0.5}, 0.0}, 9000000000000000000, t0), PoseVerdict::Accepted);
  EXPECT_EQ(t.onPose(0, Pose2{{0.1, 0.1}, 0.0}, 1000, t0 + milliseconds(100)), PoseVerdict::OutOfOrder);
  EXPECT_EQ(t.onPose(0, Pose2{{0.1, 0.1}, 0.0}, 2000, t0 + milliseconds(301)), PoseVerdict::Accepted);
  EXPECT_EQ(t.pose(0).position.x, 0.1);
  EXPECT_EQ(t.counters().clock_resets, 1u);
  EXPECT_TRUE(t.fresh(0, t0 + milliseconds(400)));
}

}  // namespace
}  // namespace grf::world
