#include "grf/drive.hpp"

#include <algorithm>
#include <cmath>

namespace grf {

double stopDistance(const RobotParams& r, double robot_radius) {
  return r.stop_distance > 0.0 ? r.stop_distance : 3.0 * robot_radius;
}

Vec2 controlledPoint(const RobotParams& r, const Pose2& pose) {
  if (r.drive == DriveKind::Holonomic) return pose.position;
  return {pose.position.x + r.lookahead * std::cos(pose.heading),
          pose.position.y + r.lookahead * std::sin(pose.heading)};
}

BaseCommand limitWheels(BaseCommand c, double axle_length, double wheel_max) {
  const double half = 0.5 * axle_length * c.wz;
  const double fastest = std::max(std::abs(c.vx - half), std::abs(c.vx + half));
  if (fastest <= wheel_max || fastest == 0.0) return c;
  const double k = wheel_max / fastest;
  return {c.vx * k, 0.0, c.wz * k};
}

BaseCommand toBaseCommand(const RobotParams& r, const Pose2& pose, Vec2 u) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  if (r.drive == DriveKind::Holonomic) {
    if (r.command_frame == CommandFrame::World) return {u.x, u.y, 0.0};
    return {c * u.x + s * u.y, -s * u.x + c * u.y, 0.0};  // R(th)^T u
  }
  const BaseCommand unicycle{c * u.x + s * u.y, 0.0, (-s * u.x + c * u.y) / r.lookahead};
  return limitWheels(unicycle, r.axle_length, r.wheel_max_speed);
}

Vec2 controlledVelocity(const RobotParams& r, const Pose2& pose, const BaseCommand& b) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  if (r.drive == DriveKind::Holonomic) {
    if (r.command_frame == CommandFrame::World) return {b.vx, b.vy};
    return {c * b.vx - s * b.vy, s * b.vx + c * b.vy};  // R(th) v
  }
  const double lw = r.lookahead * b.wz;
  return {c * b.vx - s * lw, s * b.vx + c * lw};
}

double yawOf(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

Quaternion quaternionOfYaw(double yaw) { return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)}; }

}  // namespace grf
