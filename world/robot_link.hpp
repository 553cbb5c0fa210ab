// The bridge's DDS endpoints on the robots' side (run.mode bridge): for each robot a pose reader
// on rt/<ns>/<robots.pose_topic> (PoseStamped or Odometry, sensor-data QoS: best-effort, so it
// matches reliable and best-effort publishers) and a Twist writer on rt/<ns>/<robots.cmd_topic>
// (ROS 2 default QoS: reliable, keep-last 10), as a ROS 2 node would have them. Decisions live
// in the world's core (PoseTracker, BridgeSafety); this only moves samples.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grf/dds/participant.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/dds/validate.hpp"
#include "grf/robot_interface.hpp"

namespace grf::world {

class RobotLink {
 public:
  RobotLink(dds::Participant& participant, const RobotParams& params, std::uint32_t robots);
  ~RobotLink();
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  /// Takes every pose received since the last call: `on_pose(robot, pose, reception_ns)` for
  /// each usable one; unusable ones are counted in `guard` (non-finite, invalid quaternion).
  void takePoses(dds::InputGuard& guard,
                 const std::function<void(std::uint32_t, const dds::ros2::StampedPose&, std::int64_t)>& on_pose);

  /// Sends robot `robot` its base command; false when DDS refused it.
  bool send(std::uint32_t robot, const BaseCommand& c);

  /// Robots whose pose topic has no publisher matched, or whose cmd_vel no subscriber.
  std::vector<std::uint32_t> unmatchedPoses() const;
  std::vector<std::uint32_t> unmatchedCommands() const;

 private:
  struct Endpoints;
  std::vector<std::unique_ptr<Endpoints>> robots_;
  RobotParams params_;
};

}  // namespace grf::world
