// grf-robot-emu's core: a differential-drive base integrated as exact arcs within its wheel
// limit, holonomic bases in either frame, and the motion-capture model's latency, dropouts and
// noise (deterministic from the seed).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grf/emulator/mocap.hpp"
#include "grf/emulator/robot_body.hpp"

namespace grf::emulator {
namespace {

RobotParams diffDrive() {
  RobotParams r;
  r.drive = DriveKind::DiffDrive;
  return r;
}

TEST(RobotBody, DiffDriveArcIsExactWhateverTheStep) {
  // v = 0.05 m/s, omega = 0.5 rad/s: a circle of radius 0.1 m; after pi seconds half of it.
  RobotBody coarse(diffDrive(), Pose2{{0.0, 0.0}, 0.0});
  RobotBody fine(diffDrive(), Pose2{{0.0, 0.0}, 0.0});
  coarse.command({0.05, 0.0, 0.5});
  fine.command({0.05, 0.0, 0.5});
  const double T = 2.0 * std::numbers::pi;  // half a turn at 0.5 rad/s
  coarse.advance(T);
  for (int i = 0; i < 1000; ++i) fine.advance(T / 1000);
  EXPECT_NEAR(coarse.pose().position.x, 0.0, 1e-12);
  EXPECT_NEAR(coarse.pose().position.y, 0.2, 1e-12);
  EXPECT_NEAR(std::abs(coarse.pose().heading), std::numbers::pi, 1e-12);
  EXPECT_NEAR(fine.pose().position.x, coarse.pose().position.x, 1e-12);
  EXPECT_NEAR(fine.pose().position.y, coarse.pose().position.y, 1e-12);
}

TEST(RobotBody, DiffDriveHoldsItsWheelsWithinTheLimitAndIgnoresLinearY) {
  RobotBody b(diffDrive(), Pose2{{0.0, 0.0}, 0.0});
  b.command({1.0, 0.3, 0.0});  // far beyond 0.128 m/s
  EXPECT_NEAR(b.current().vx, 0.128, 1e-15);
  EXPECT_EQ(b.current().vy, 0.0);
  b.advance(1.0);
  EXPECT_NEAR(b.pose().position.x, 0.128, 1e-15);
  EXPECT_EQ(b.pose().position.y, 0.0);
}

TEST(RobotBody, HolonomicWorldAndBodyFrames) {
  RobotParams world;
  RobotBody w(world, Pose2{{1.0, 1.0}, std::numbers::pi / 2});
  w.command({0.1, 0.0, 3.0});  // angular.z ignored
  w.advance(2.0);
  EXPECT_NEAR(w.pose().position.x, 1.2, 1e-15);
  EXPECT_NEAR(w.pose().heading, std::numbers::pi / 2, 0.0);
  RobotParams body;
  body.command_frame = CommandFrame::Body;
  RobotBody b(body, Pose2{{0.0, 0.0}, std::numbers::pi / 2});
  b.command({0.1, 0.0, 0.0});  // forward = +y in the world
  b.advance(1.0);
  EXPECT_NEAR(b.pose().position.x, 0.0, 1e-15);
  EXPECT_NEAR(b.pose().position.y, 0.1, 1e-15);
}

TEST(RobotBody, StartsWithItsControlledPointAtTheGivenPosition) {
  const RobotParams r = diffDrive();
  const Pose2 base = baseForControlledPoint(r, {0.3, -0.2}, 1.0);
  const Vec2 p = controlledPoint(r, base);
  EXPECT_NEAR(p.x, 0.3, 1e-15);
  EXPECT_NEAR(p.y, -0.2, 1e-15);
}

TEST(Mocap, PublishesEachCaptureAfterTheLatencyInOrder) {
  EmulatorParams e;
  e.latency_s = 0.05;
  Mocap m(e, 1, 0);
  ASSERT_TRUE(m.capture(0.00, Pose2{{1.0, 0.0}, 0.0}));
  ASSERT_TRUE(m.capture(0.02, Pose2{{2.0, 0.0}, 0.0}));
  EXPECT_FALSE(m.due(0.049).has_value());
  auto c = m.due(0.05);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pose.position.x, 1.0);  // no noise configured: exact
  EXPECT_EQ(c->captured_at_s, 0.0);
  EXPECT_FALSE(m.due(0.06).has_value());
  c = m.due(0.07);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pose.position.x, 2.0);
}

TEST(Mocap, DropoutsAndNoiseAreDeterministicAndAtTheirRates) {
  EmulatorParams e;
  e.dropout = 0.2;
  e.position_noise = 0.001;
  Mocap a(e, 7, 3), b(e, 7, 3), other(e, 7, 4);
  int kept = 0, same = 0, differs = 0;
  double sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const bool ka = a.capture(i, Pose2{}), kb = b.capture(i, Pose2{});
    other.capture(i, Pose2{});
    ASSERT_EQ(ka, kb);
    auto ca = a.due(i), cb = b.due(i), co = other.due(i);
    if (ka) {
      ++kept;
      ASSERT_TRUE(ca && cb);
      same += ca->pose.position.x == cb->pose.position.x;
      sum2 += ca->pose.position.x * ca->pose.position.x;
      if (co) differs += co->pose.position.x != ca->pose.position.x;
    }
  }
  EXPECT_EQ(same, kept);         // same seed and robot: the same draws
  EXPECT_GT(differs, kept / 2);  // another robot: other draws
  EXPECT_NEAR(1.0 - static_cast<double>(kept) / n, 0.2, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / kept), 0.001, 0.00005);
  EXPECT_EQ(a.dropped(), static_cast<std::uint64_t>(n - kept));
}

}  // namespace
}  // namespace grf::emulator
