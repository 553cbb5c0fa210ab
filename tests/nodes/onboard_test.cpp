// Onboard agents' decisions (agent/core/onboard.hpp): which own poses are taken and when they are
// too old, what the agent shows its peers, and the Twist it
// sends (the controller's, mapped for the base, or zero for a safety stop).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>

#include "grf/agent/onboard.hpp"
#include "grf/drive.hpp"

namespace grf::agent {
namespace {

using namespace std::chrono_literals;
using Clock = OnboardPilot::Clock;

// ---- OnboardPilot ----------------------------------------------------------------------------------

OnboardSettings holonomic(double timeout = 0.3) {
  OnboardSettings s;
  s.robot.drive = DriveKind::Holonomic;
  s.robot.command_frame = CommandFrame::World;
  s.robot.pose_timeout_s = timeout;
  s.id = 3;
  s.group = 1;
  s.arena_half_width = 1.0;
  s.stop_distance = 0.1;
  return s;
}

OnboardSettings diffDrive() {
  OnboardSettings s = holonomic();
  s.robot.drive = DriveKind::DiffDrive;
  s.robot.lookahead = 0.03;
  s.robot.axle_length = 0.053;
  s.robot.wheel_max_speed = 0.128;
  return s;
}

Pose2 pose(double x, double y, double heading = 0.0) { return {{x, y}, heading}; }

Neighbourhood withNeighbours(std::initializer_list<Vec2> rel) {
  Neighbourhood nb;
  std::uint32_t id = 10;
  for (const Vec2 r : rel) nb.neighbours.push_back({id++, 0, r, {}});
  return nb;
}

TEST(OnboardPilot, PosesWhoseStampIsNotNewerAreDroppedUnlessFromAnotherWriter) {
  OnboardPilot p(holonomic());
  const auto t0 = Clock::now();
  EXPECT_FALSE(p.seen());
  EXPECT_EQ(p.onPose(pose(0.1, 0.2), 1000, t0, true), PoseVerdict::Accepted);
  EXPECT_EQ(p.onPose(pose(0.5, 0.5), 1000, t0 + 1ms, false), PoseVerdict::NotNewer) << "a repeat";
  EXPECT_EQ(p.onPose(pose(0.5, 0.5), 900, t0 + 2ms, false), PoseVerdict::NotNewer) << "reordered";
  EXPECT_DOUBLE_EQ(p.pose().position.x, 0.1);
  EXPECT_EQ(p.onPose(pose(0.3, 0.2), 1001, t0 + 3ms, false), PoseVerdict::Accepted);
  // A restarted driver may stamp from its own start again.
  EXPECT_EQ(p.onPose(pose(0.4, 0.2), 5, t0 + 4ms, true), PoseVerdict::Accepted);
  EXPECT_EQ(p.onPose(pose(0.4, 0.2), 6, t0 + 5ms, false), PoseVerdict::Accepted);
  EXPECT_EQ(p.counters().poses, 4u);
  EXPECT_EQ(p.counters().poses_not_newer, 2u);
}

TEST(OnboardPilot, APoseIsFreshForTheTimeoutAfterItArrivedAndGoingStaleIsReportedOnce) {
  OnboardPilot p(holonomic(0.3));
  const auto t0 = Clock::now();
  EXPECT_EQ(p.check(t0 + 10s), OnboardPilot::PoseChange::None) << "no pose yet is not a timeout";
  EXPECT_FALSE(p.staleAt().has_value());
  p.onPose(pose(0, 0), 1, t0, false);
  EXPECT_TRUE(p.fresh(t0 + 300ms));
  EXPECT_FALSE(p.fresh(t0 + 301ms));
  EXPECT_EQ(*p.staleAt(), t0 + 300ms);
  EXPECT_NEAR(p.poseAge(t0 + 250ms), 0.25, 1e-9);
  EXPECT_EQ(p.check(t0 + 200ms), OnboardPilot::PoseChange::None);
  EXPECT_EQ(p.check(t0 + 400ms), OnboardPilot::PoseChange::BecameStale);
  EXPECT_EQ(p.check(t0 + 500ms), OnboardPilot::PoseChange::None) << "once";
  EXPECT_EQ(p.check(t0 + 900ms), OnboardPilot::PoseChange::None);
  p.onPose(pose(0, 0), 2, t0 + 1s, false);
  EXPECT_EQ(p.check(t0 + 1s), OnboardPilot::PoseChange::Recovered);
  EXPECT_EQ(p.check(t0 + 1100ms), OnboardPilot::PoseChange::None);
  EXPECT_EQ(p.check(t0 + 2s), OnboardPilot::PoseChange::BecameStale);
  EXPECT_EQ(p.counters().pose_timeouts, 2u);
}

TEST(OnboardPilot, AHolonomicRobotIsItsCentreMovingWithItsLastCommand) {
  OnboardPilot p(holonomic());
  const auto t0 = Clock::now();
  p.onPose(pose(0.2, -0.4, 1.0), 1, t0, false);
  RobotState own = p.own();
  EXPECT_EQ(own.id, 3u);
  EXPECT_EQ(own.group, 1u);
  EXPECT_EQ(own.position, (Vec2{0.2, -0.4}));
  EXPECT_EQ(own.velocity, (Vec2{0.0, 0.0})) << "nothing commanded yet";
  const auto c = p.command({0.05, -0.02}, {}, t0 + 10ms);
  EXPECT_EQ(c.stop, StopReason::None);
  EXPECT_DOUBLE_EQ(c.base.vx, 0.05) << "world frame: the velocity as it is";
  EXPECT_DOUBLE_EQ(c.base.vy, -0.02);
  EXPECT_DOUBLE_EQ(c.base.wz, 0.0);
  own = p.own();
  EXPECT_DOUBLE_EQ(own.velocity.x, 0.05);
  EXPECT_DOUBLE_EQ(own.velocity.y, -0.02);
  p.stop(StopReason::StalePose);
  EXPECT_EQ(p.own().velocity, (Vec2{0.0, 0.0})) << "a stopped robot stands";
}

TEST(OnboardPilot, ABodyFrameBaseGetsTheVelocityInItsFrame) {
  OnboardSettings s = holonomic();
  s.robot.command_frame = CommandFrame::Body;
  OnboardPilot p(s);
  const auto t0 = Clock::now();
  p.onPose(pose(0, 0, M_PI / 2), 1, t0, false);
  const auto c = p.command({0.0, 0.1}, {}, t0);
  EXPECT_NEAR(c.base.vx, 0.1, 1e-12) << "facing +y: world +y is body +x";
  EXPECT_NEAR(c.base.vy, 0.0, 1e-12);
  EXPECT_NEAR(p.own().velocity.y, 0.1, 1e-12);
}

TEST(OnboardPilot, ADiffDriveRobotIsItsLookAheadPointWithTheWheelLimit) {
  const OnboardSettings s = diffDrive();
  OnboardPilot p(s);
  const auto t0 = Clock::now();
  const Pose2 at = pose(0.1, 0.1, M_PI / 4);
  p.onPose(at, 1, t0, false);
  const RobotState own = p.own();
  EXPECT_NEAR(own.position.x, 0.1 + 0.03 * std::cos(M_PI / 4), 1e-15);
  EXPECT_NEAR(own.position.y, 0.1 + 0.03 * std::sin(M_PI / 4), 1e-15);
  // Forward and to the left at once (0.1 m/s each in the body frame): more than the wheels can
  // do, scaled down along the same path.
  const Vec2 u{0.1 * std::cos(M_PI / 4) - 0.1 * std::sin(M_PI / 4),
               0.1 * std::sin(M_PI / 4) + 0.1 * std::cos(M_PI / 4)};
  const auto c = p.command(u, {}, t0);
  const BaseCommand expected = toBaseCommand(s.robot, at, u);
  EXPECT_DOUBLE_EQ(c.base.vx, expected.vx);
  EXPECT_DOUBLE_EQ(c.base.wz, expected.wz);
  EXPECT_DOUBLE_EQ(c.base.vy, 0.0);
  const double half = 0.5 * s.robot.axle_length * c.base.wz;
  EXPECT_LE(std::max(std::fabs(c.base.vx - half), std::fabs(c.base.vx + half)), s.robot.wheel_max_speed + 1e-12);
  const Vec2 v = p.own().velocity;
  const Vec2 achieved = controlledVelocity(s.robot, at, c.base);
  EXPECT_DOUBLE_EQ(v.x, achieved.x);
  EXPECT_DOUBLE_EQ(v.y, achieved.y);
  EXPECT_LT(std::hypot(v.x, v.y), std::hypot(u.x, u.y)) << "the wheel limit slows it";
  EXPECT_NEAR(v.x * u.y - v.y * u.x, 0.0, 1e-12) << "in the commanded direction";
}

TEST(OnboardPilot, NoCommandWithoutAFreshPose) {
  OnboardPilot p(holonomic(0.3));
  const auto t0 = Clock::now();
  auto c = p.command({0.1, 0.0}, {}, t0);
  EXPECT_EQ(c.stop, StopReason::NoPose);
  EXPECT_EQ(c.base.vx, 0.0);
  p.onPose(pose(0, 0), 1, t0, false);
  EXPECT_EQ(p.command({0.1, 0.0}, {}, t0 + 100ms).stop, StopReason::None);
  c = p.command({0.1, 0.0}, {}, t0 + 400ms);
  EXPECT_EQ(c.stop, StopReason::StalePose) << "the pose went stale between the tick and the answer";
  EXPECT_EQ(c.base.vx, 0.0);
  EXPECT_EQ(p.lastCommand().vx, 0.0);
  EXPECT_EQ(p.counters().commands, 1u);
  EXPECT_EQ(p.counters().stops, 2u);
  p.stop(StopReason::Leaving);
  EXPECT_EQ(p.counters().stops, 2u) << "leaving is not a safety stop";
}

TEST(OnboardPilot, OutsideTheArenaOnlyACommandBackInGoes) {
  OnboardPilot p(holonomic());
  const auto t0 = Clock::now();
  p.onPose(pose(1.05, 0.5), 1, t0, false);
  EXPECT_EQ(p.command({0.1, 0.0}, {}, t0).stop, StopReason::Arena);
  EXPECT_EQ(p.command({0.0, 0.1}, {}, t0).stop, StopReason::Arena) << "along the wall, still out";
  EXPECT_EQ(p.command({-0.1, 0.1}, {}, t0).stop, StopReason::None) << "back in";
  p.onPose(pose(-1.05, -1.2), 2, t0, false);
  EXPECT_EQ(p.command({0.1, -0.1}, {}, t0).stop, StopReason::Arena) << "out on both axes, in on one only";
  EXPECT_EQ(p.command({0.1, 0.1}, {}, t0).stop, StopReason::None);
  p.onPose(pose(0.99, 0.99), 3, t0, false);
  EXPECT_EQ(p.command({0.1, 0.1}, {}, t0).stop, StopReason::None) << "inside";
  EXPECT_EQ(p.counters().arena_stops, 3u);
}

TEST(OnboardPilot, TooCloseToANeighbourOnlyACommandThatApproachesNoneGoes) {
  OnboardPilot p(holonomic());  // stop distance 0.1
  const auto t0 = Clock::now();
  p.onPose(pose(0, 0), 1, t0, false);
  const Neighbourhood close = withNeighbours({{0.08, 0.0}, {0.0, 0.5}});
  EXPECT_EQ(p.command({0.1, 0.0}, close, t0).stop, StopReason::Proximity) << "towards the close one";
  EXPECT_EQ(p.command({0.1, 0.01}, close, t0).stop, StopReason::Proximity);
  EXPECT_EQ(p.command({-0.1, 0.0}, close, t0).stop, StopReason::None) << "away";
  EXPECT_EQ(p.command({0.0, 0.1}, close, t0).stop, StopReason::None) << "past it, and towards a far one";
  const Neighbourhood two = withNeighbours({{0.05, 0.05}, {-0.05, 0.05}});
  EXPECT_EQ(p.command({0.0, 0.1}, two, t0).stop, StopReason::Proximity);
  EXPECT_EQ(p.command({0.0, -0.1}, two, t0).stop, StopReason::None) << "away from both";
  EXPECT_EQ(p.command({0.1, 0.0}, withNeighbours({{0.2, 0.0}}), t0).stop, StopReason::None) << "not close";
  EXPECT_EQ(p.counters().proximity_stops, 3u);
  EXPECT_EQ(p.counters().stops, 3u);
  EXPECT_EQ(p.counters().commands, 4u);
}

}  // namespace
}  // namespace grf::agent
