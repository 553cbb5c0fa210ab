// The mapping from the velocity an agent commands (a single integrator's, world frame) to what
// a robot's base takes, and back: holonomic bases take it as it is (world or body frame);
// differential-drive bases take (v, omega) by the look-ahead mapping. The point P at distance l
// ahead of the axle's centre, P = c + l (cos th, sin th), moves with
//   dP/dt = R(th) [v, l omega]^T,
// so the unicycle command that moves P with velocity u is
//   v = cos th ux + sin th uy,   omega = (-sin th ux + cos th uy) / l.
// Wheel rim speeds are v -/+ omega b/2 (b the axle length); when one exceeds the limit, both
// are scaled by the same factor, which keeps the path's curvature.
#pragma once

#include "grf/robot_interface.hpp"
#include "grf/types.hpp"

namespace grf {

// What a ROS Twist carries for a planar base: linear.x, linear.y (m/s), angular.z (rad/s).
struct BaseCommand {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

struct Pose2 {
  Vec2 position;         // of the base's centre (the axle's centre)
  double heading = 0.0;  // rad, counter-clockwise from the world's x axis
};

// The point the agents see and command: the look-ahead point of a differential-drive base,
// the centre of a holonomic one.
Vec2 controlledPoint(const RobotParams& r, const Pose2& pose);

// The base command that moves the controlled point with world-frame velocity u, within the
// wheel limit (differential drive) ...
BaseCommand toBaseCommand(const RobotParams& r, const Pose2& pose, Vec2 u);

// ... and the world-frame velocity of the controlled point that a base command gives.
Vec2 controlledVelocity(const RobotParams& r, const Pose2& pose, const BaseCommand& c);

// Differential drive: (v, omega) scaled so that neither wheel exceeds `wheel_max`.
BaseCommand limitWheels(BaseCommand c, double axle_length, double wheel_max);

// Heading of a unit quaternion's rotation about z (its yaw), and the quaternion of a yaw.
double yawOf(double qx, double qy, double qz, double qw);
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
Quaternion quaternionOfYaw(double yaw);

}  // namespace grf
