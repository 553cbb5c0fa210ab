// ROS 2 names on the DDS wire, as rmw_fastrtps (and rmw_cyclonedds) form them: the ROS topic
// /robot_3/cmd_vel is the DDS topic "rt/robot_3/cmd_vel" (ros2/design, "Topic and Service name
// mapping to DDS"; rmw's ROS_TOPIC_PREFIX "rt"), and the message pkg/msg/Name is the DDS type
// "pkg::msg::dds_::Name_" (idl/Ros2Types.idl spells those names out).
#pragma once

#include <cstdint>
#include <string>

#include "grf/robot_interface.hpp"

namespace grf::ros {

inline constexpr const char* kTopicPrefix = "rt";

// The namespace of robot `id`: the template with "{id}" replaced ("robot_{id}" -> "robot_3").
std::string robotNamespace(const std::string& ns_template, std::uint32_t id);

// "rt/<ns>/<topic>", or "rt/<topic>" when the namespace is empty. Leading and trailing slashes of
// the parts are not part of the name.
std::string ddsTopic(const std::string& ros_namespace, const std::string& topic);

// The DDS topics of robot `id`.
std::string poseTopic(const RobotParams& r, std::uint32_t id);
std::string cmdTopic(const RobotParams& r, std::uint32_t id);

// Why `name` is not a valid relative ROS 2 topic name or namespace (tokens of letters, digits and
// '_' separated by single '/', a token not starting with a digit, no "__"), or "" when it is.
// `allow_id` accepts the "{id}" placeholder (namespace templates).
std::string invalidRosName(const std::string& name, bool allow_id);

}  // namespace grf::ros
