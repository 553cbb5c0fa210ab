#pragma once
// grf-swarm's side of the ROS 2 wire (idl/Ros2Types.idl, grf/ros_names.hpp): the QoS of the
// robots' topics as ROS 2 sets them, and the conversions between ROS messages and the core's
// planar poses and base commands. Used by the bridge (grf-world --mode bridge), grf-robot-emu
// and onboard agents.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <cstdint>
#include <string>

#include "Ros2Types.h"
#include "grf/dds/validate.hpp"
#include "grf/drive.hpp"

namespace grf::dds::ros2 {

/// rclcpp's profiles (rmw_qos_profile_default and rmw_qos_profile_sensor_data): Default is
/// reliable, volatile, keep-last 10; SensorData is best-effort, volatile, keep-last 5.
enum class Profile { Default, SensorData };

eprosima::fastdds::dds::DataWriterQos writerQos(Profile profile);
eprosima::fastdds::dds::DataReaderQos readerQos(Profile profile);

/// A robot's pose as it came in: the planar pose and the message's header stamp.
struct StampedPose {
  Pose2 pose;
  std::int64_t stamp_ns = 0;
};

/// The planar pose of a PoseStamped or an Odometry (its pose.pose), or why it is unusable:
/// NonFinite for a NaN or infinite field, Invalid for a quaternion far from unit length
/// (|q| outside [0.9, 1.1]) or a negative stamp.
Reject fromMsg(const geometry_msgs::msg::dds_::PoseStamped_& m, StampedPose& out);
Reject fromMsg(const nav_msgs::msg::dds_::Odometry_& m, StampedPose& out);

void toMsg(const StampedPose& p, const std::string& frame_id, geometry_msgs::msg::dds_::PoseStamped_& out);
/// Odometry of a planar base: the pose, and its body-frame velocity `body` (child_frame_id).
void toMsg(const StampedPose& p, const BaseCommand& body, const std::string& frame_id,
           const std::string& child_frame_id, nav_msgs::msg::dds_::Odometry_& out);

void toMsg(const BaseCommand& c, geometry_msgs::msg::dds_::Twist_& out);
/// A Twist as a planar base takes it (linear.x, linear.y, angular.z), or NonFinite.
Reject fromMsg(const geometry_msgs::msg::dds_::Twist_& m, BaseCommand& out);

}  // namespace grf::dds::ros2
