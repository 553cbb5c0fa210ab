// ROS 2 topic names on the DDS wire (grf/ros_names.hpp), and the scenario's checks of them.
#include <gtest/gtest.h>

#include <string>

#include "grf/ros_names.hpp"
#include "grf/scenario.hpp"

namespace grf::ros {
namespace {

TEST(RosNames, TopicsAsRmwFormsThem) {
  EXPECT_EQ(ddsTopic("robot_3", "cmd_vel"), "rt/robot_3/cmd_vel");
  EXPECT_EQ(ddsTopic("/robot_3/", "/cmd_vel"), "rt/robot_3/cmd_vel");
  EXPECT_EQ(ddsTopic("", "cmd_vel"), "rt/cmd_vel");
  EXPECT_EQ(ddsTopic("swarm/epuck_1", "odom"), "rt/swarm/epuck_1/odom");
}

TEST(RosNames, PerRobotNamespacesFromTheTemplate) {
  RobotParams r;
  EXPECT_EQ(robotNamespace("robot_{id}", 12), "robot_12");
  EXPECT_EQ(robotNamespace("g{id}/r{id}", 4), "g4/r4");
  EXPECT_EQ(robotNamespace("fixed", 4), "fixed");
  EXPECT_EQ(poseTopic(r, 7), "rt/robot_7/pose");
  EXPECT_EQ(cmdTopic(r, 7), "rt/robot_7/cmd_vel");
  r.ros_namespace = "";
  r.pose_topic = "odom";
  EXPECT_EQ(poseTopic(r, 0), "rt/odom");
}

TEST(RosNames, InvalidNamesSayWhy) {
  EXPECT_EQ(invalidRosName("robot_{id}", true), "");
  EXPECT_EQ(invalidRosName("cmd_vel", false), "");
  EXPECT_NE(invalidRosName("robot_{id}", false), "");  // '{' outside a namespace template
  EXPECT_NE(invalidRosName("{id}", true), "");         // a token starting with a digit
  EXPECT_NE(invalidRosName("a//b", false), "");
  EXPECT_NE(invalidRosName("a__b", false), "");
  EXPECT_NE(invalidRosName("cmd-vel", false), "");
  EXPECT_NE(invalidRosName("3d/pose", false), "");
}

std::string errorOf(const std::vector<std::string>& set) {
  try {
    parseScenario("", "<test>", set);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RosNames, TheScenarioRejectsBadNamesNamingTheKey) {
  const std::string e = errorOf({"robots.cmd_topic=cmd-vel"});
  EXPECT_NE(e.find("robots.cmd_topic"), std::string::npos) << e;
  EXPECT_NE(e.find("not a valid ROS 2 name"), std::string::npos) << e;
  EXPECT_NE(errorOf({"robots.pose_topic=\"\""}).find("empty"), std::string::npos);
  EXPECT_NE(errorOf({"robots.namespace=robot {id}"}).find("robots.namespace"), std::string::npos);
  EXPECT_EQ(errorOf({"robots.namespace=\"\""}), "");
  EXPECT_NE(errorOf({"robots.drive=tank"}).find("holonomic, diff_drive"), std::string::npos);
  EXPECT_EQ(errorOf({"run.mode=bridge"}), "");
}

}  // namespace
}  // namespace grf::ros
