// How the swarm meets real robots (or the emulator standing in for them): the `robots` and
// `emulator` sections of a scenario. Robots speak ROS 2 on the wire (grf/ros_names.hpp):
// a pose topic in, a Twist on cmd_vel out, each under a per-robot namespace.
#pragma once

#include <cstdint>
#include <string>

namespace grf {

enum class DriveKind { Holonomic, DiffDrive };
enum class CommandFrame { World, Body };
enum class PoseMessage { PoseStamped, Odometry };

struct RobotParams {
  // ROS namespace of robot i: "{id}" becomes the robot id ("" puts the topics at the root, for
  // one robot per domain). Topics are relative to it: /robot_3/pose, /robot_3/cmd_vel.
  std::string ros_namespace = "robot_{id}";
  std::string pose_topic = "pose";
  PoseMessage pose_type = PoseMessage::PoseStamped;
  std::string cmd_topic = "cmd_vel";
  DriveKind drive = DriveKind::Holonomic;
  // Holonomic robots: Twist.linear in the world frame (Crazyswarm-style) or the body frame.
  CommandFrame command_frame = CommandFrame::World;
  // Differential drive: the controlled point lies this far ahead of the wheel axle's centre;
  // the agents see that point (it moves as a single integrator: see grf/drive.hpp).
  double lookahead = 0.03;
  double axle_length = 0.053;      // distance between the wheels (e-puck: 53 mm)
  double wheel_max_speed = 0.128;  // rim speed limit of each wheel, m/s (e-puck: 1000 steps/s x 0.128 mm)
  double pose_timeout_s = 0.3;     // a pose older than this stops the robot
  // Two robots whose centres come closer than this are stopped (each may still move away).
  // 0: three robot radii (metrics.robot_radius), a gap of one radius between the bodies.
  double stop_distance = 0.0;
};

// grf-robot-emu: what the emulated hardware does (world frame, metres, seconds).
struct EmulatorParams {
  double pose_rate_hz = 50.0;     // motion-capture rate of the published poses
  double integration_hz = 200.0;  // kinematics integration rate
  double position_noise = 0.0;    // standard deviation of each published coordinate, m
  double heading_noise = 0.0;     // standard deviation of the published heading, rad
  double latency_s = 0.0;         // a pose is published this long after it was captured
  double dropout = 0.0;           // probability that a captured pose is never published
};

// stop_distance with its default resolved.
double stopDistance(const RobotParams& r, double robot_radius);

}  // namespace grf
