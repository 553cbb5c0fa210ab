#include "robot_link.hpp"

#include "Ros2TypesPubSubTypes.h"
#include "grf/dds/pubsub.hpp"
#include "grf/ros_names.hpp"

namespace grf::world {

namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;

struct RobotLink::Endpoints {
  std::string pose_topic;
  std::unique_ptr<dds::Reader<gm::PoseStamped_PubSubType>> pose_r;
  std::unique_ptr<dds::Reader<nav_msgs::msg::dds_::Odometry_PubSubType>> odom_r;
  std::unique_ptr<dds::Writer<gm::Twist_PubSubType>> cmd_w;
};

RobotLink::RobotLink(dds::Participant& p, const RobotParams& params, std::uint32_t robots) : params_(params) {
  const auto reader_qos = dds::ros2::readerQos(dds::ros2::Profile::SensorData);
  const auto writer_qos = dds::ros2::writerQos(dds::ros2::Profile::Default);
  for (std::uint32_t i = 0; i < robots; ++i) {
    auto e = std::make_unique<Endpoints>();
    e->pose_topic = ros::poseTopic(params, i);
    if (params.pose_type == PoseMessage::PoseStamped) {
      e->pose_r = std::make_unique<dds::Reader<gm::PoseStamped_PubSubType>>(p, e->pose_topic.c_str(), reader_qos);
    } else {
      e->odom_r =
          std::make_unique<dds::Reader<nav_msgs::msg::dds_::Odometry_PubSubType>>(p, e->pose_topic.c_str(), reader_qos);
    }
    e->cmd_w = std::make_unique<dds::Writer<gm::Twist_PubSubType>>(p, ros::cmdTopic(params, i).c_str(), writer_qos);
    robots_.push_back(std::move(e));
  }
}

RobotLink::~RobotLink() = default;

void RobotLink::takePoses(
    dds::InputGuard& guard,
    const std::function<void(std::uint32_t, const dds::ros2::StampedPose&, std::int64_t)>& on_pose) {
  fdds::SampleInfo info;
  gm::PoseStamped_ pose;
  nav_msgs::msg::dds_::Odometry_ odom;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    Endpoints& e = *robots_[i];
    auto handle = [&](dds::Reject r, const dds::ros2::StampedPose& sp) {
      if (!guard.check(r, [&] { return "robot " + std::to_string(i) + " (" + e.pose_topic + ")"; })) return;
      on_pose(i, sp, info.reception_timestamp.to_ns());
    };
    dds::ros2::StampedPose sp;
    if (e.pose_r) {
      while (e.pose_r->take(pose, info)) {
        if (info.valid_data) handle(dds::ros2::fromMsg(pose, sp), sp);
      }
    } else {
      while (e.odom_r->take(odom, info)) {
        if (info.valid_data) handle(dds::ros2::fromMsg(odom, sp), sp);
      }
    }
  }
}

bool RobotLink::send(std::uint32_t robot, const BaseCommand& c) {
  gm::Twist_ t;
  dds::ros2::toMsg(c, t);
  return robots_[robot]->cmd_w->write(t);
}

std::vector<std::uint32_t> RobotLink::unmatchedPoses() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    const Endpoints& e = *robots_[i];
    if ((e.pose_r ? e.pose_r->matched() : e.odom_r->matched()) < 1) out.push_back(i);
  }
  return out;
}

std::vector<std::uint32_t> RobotLink::unmatchedCommands() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i]->cmd_w->matched() < 1) out.push_back(i);
  }
  return out;
}

}  // namespace grf::world
