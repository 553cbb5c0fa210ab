// The velocity an agent commands, as a holonomic or differential-drive base takes it
// (grf/drive.hpp): the look-ahead mapping is exact for the controlled point, wheel limits keep
// the curvature, frames and quaternions are hand-checkable.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grf/drive.hpp"

namespace grf {
namespace {

RobotParams diffDrive() {
  RobotParams r;
  r.drive = DriveKind::DiffDrive;
  r.lookahead = 0.03;
  r.axle_length = 0.053;
  r.wheel_max_speed = 0.128;
  return r;
}

TEST(Drive, HolonomicWorldFrameIsTheCommandItself) {
  RobotParams r;
  const Pose2 pose{{0.2, -0.1}, 1.0};
  const BaseCommand c = toBaseCommand(r, pose, {0.05, -0.02});
  EXPECT_EQ(c.vx, 0.05);
  EXPECT_EQ(c.vy, -0.02);
  EXPECT_EQ(c.wz, 0.0);
  const Vec2 back = controlledVelocity(r, pose, c);
  EXPECT_EQ(back.x, 0.05);
  EXPECT_EQ(back.y, -0.02);
  EXPECT_EQ(controlledPoint(r, pose).x, 0.2);
}

TEST(Drive, HolonomicBodyFrameRotatesByMinusTheHeading) {
  RobotParams r;
  r.command_frame = CommandFrame::Body;
  const Pose2 pose{{0.0, 0.0}, std::numbers::pi / 2};        // facing +y
  const BaseCommand c = toBaseCommand(r, pose, {0.0, 0.1});  // straight ahead
  EXPECT_NEAR(c.vx, 0.1, 1e-15);
  EXPECT_NEAR(c.vy, 0.0, 1e-15);
  const Vec2 back = controlledVelocity(r, pose, c);
  EXPECT_NEAR(back.x, 0.0, 1e-15);
  EXPECT_NEAR(back.y, 0.1, 1e-15);
}

TEST(Drive, LookAheadMappingByHand) {
  const RobotParams r = diffDrive();
  // Facing +x, asked to move the point sideways (+y) at 0.03 m/s: no forward speed, and
  // omega = 0.03 / 0.03 = 1 rad/s; wheels at -/+ 0.0265 m/s, within the limit.
  const Pose2 pose{{0.0, 0.0}, 0.0};
  const BaseCommand c = toBaseCommand(r, pose, {0.0, 0.03});
  EXPECT_NEAR(c.vx, 0.0, 1e-15);
  EXPECT_NEAR(c.wz, 1.0, 1e-12);
  EXPECT_EQ(c.vy, 0.0);
  const Vec2 p = controlledPoint(r, pose);
  EXPECT_NEAR(p.x, 0.03, 1e-15);
  EXPECT_NEAR(p.y, 0.0, 1e-15);
}

TEST(Drive, TheControlledPointMovesWithTheCommandedVelocityWithinTheLimits) {
  const RobotParams r = diffDrive();
  for (double heading : {-2.5, -1.0, 0.0, 0.4, 1.7, 3.0}) {
    for (Vec2 u : {Vec2{0.05, 0.0}, Vec2{-0.03, 0.04}, Vec2{0.0, -0.06}, Vec2{0.02, 0.02}}) {
      const Pose2 pose{{0.1, 0.2}, heading};
      const BaseCommand c = toBaseCommand(r, pose, u);
      const double half = 0.5 * r.axle_length * c.wz;
      if (std::max(std::abs(c.vx - half), std::abs(c.vx + half)) < r.wheel_max_speed - 1e-12) {
        const Vec2 v = controlledVelocity(r, pose, c);
        EXPECT_NEAR(v.x, u.x, 1e-12) << heading;
        EXPECT_NEAR(v.y, u.y, 1e-12) << heading;
      }
    }
  }
}

TEST(Drive, WheelLimitScalesBothWheelsAndKeepsTheCurvature) {
  // v = 0.2, omega = 2: wheels 0.2 -/+ 0.053 -> 0.147 and 0.253; the faster one is held at 0.128.
  const BaseCommand c = limitWheels({0.2, 0.0, 2.0}, 0.053, 0.128);
  const double k = 0.128 / 0.253;
  EXPECT_NEAR(c.vx, 0.2 * k, 1e-15);
  EXPECT_NEAR(c.wz, 2.0 * k, 1e-15);
  EXPECT_NEAR(c.wz / c.vx, 10.0, 1e-12);  // the same curvature
  EXPECT_NEAR(c.vx + 0.5 * 0.053 * c.wz, 0.128, 1e-15);
  // Within the limit: untouched.
  const BaseCommand slow = limitWheels({0.05, 0.0, 0.5}, 0.053, 0.128);
  EXPECT_EQ(slow.vx, 0.05);
  EXPECT_EQ(slow.wz, 0.5);
  // Spinning in place at the limit: 0.128 / 0.0265 rad/s.
  const BaseCommand spin = limitWheels({0.0, 0.0, 100.0}, 0.053, 0.128);
  EXPECT_NEAR(spin.wz, 0.128 / 0.0265, 1e-12);
}

TEST(Drive, QuaternionYawRoundTrip) {
  for (double yaw : {-3.0, -1.5707963267948966, -0.2, 0.0, 0.7, 2.9}) {
    const Quaternion q = quaternionOfYaw(yaw);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-15);
    EXPECT_NEAR(yawOf(q.x, q.y, q.z, q.w), yaw, 1e-12);
  }
  // 90 degrees about z by hand: (0, 0, sin 45, cos 45).
  EXPECT_NEAR(yawOf(0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)), std::numbers::pi / 2, 1e-12);
}

TEST(Drive, StopDistanceDefaultsToThreeRadii) {
  RobotParams r;
  EXPECT_DOUBLE_EQ(stopDistance(r, 0.037), 0.111);
  r.stop_distance = 0.08;
  EXPECT_EQ(stopDistance(r, 0.037), 0.08);
}

}  // namespace
}  // namespace grf
