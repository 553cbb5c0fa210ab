// One emulated robot's base (grf-robot-emu): the last base command it was given, within its
// limits, integrated as hardware moves. DDS-free, unit-tested.
#pragma once

#include "grf/drive.hpp"
#include "grf/robot_interface.hpp"

namespace grf::emulator {

class RobotBody {
 public:
  RobotBody(const RobotParams& params, Pose2 start) : params_(params), pose_(start) {}

  /// The command the base runs from now on (like a motor driver: until the next one). A
  /// differential-drive base holds its wheels within the limit (same curvature) and ignores
  /// linear.y; a holonomic base takes (vx, vy) in its command frame and ignores angular.z.
  void command(const BaseCommand& c);

  /// Moves the base for dt seconds: straight lines, or exact arcs for a turning differential
  /// drive (no integration error whatever the rate).
  void advance(double dt);

  const Pose2& pose() const { return pose_; }
  const BaseCommand& current() const { return cmd_; }

 private:
  RobotParams params_;
  Pose2 pose_;
  BaseCommand cmd_;
};

/// Where a robot's base starts so that its controlled point (grf::controlledPoint) is the
/// scenario's initial position `point`, facing `heading`.
Pose2 baseForControlledPoint(const RobotParams& params, Vec2 point, double heading);

}  // namespace grf::emulator
