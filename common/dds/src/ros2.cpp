#include "grf/dds/ros2.hpp"

#include <cmath>

namespace grf::dds::ros2 {

namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;

namespace {

template <class Qos>
void applyProfile(Qos& q, Profile p) {
  q.reliability().kind = p == Profile::Default ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = p == Profile::Default ? 10 : 5;
  // No data-sharing: the other side may be another process, vendor or host (fastdds-2.9.md).
  q.data_sharing().off();
}

bool finite(double v) { return std::isfinite(v); }

Reject fromPose(const gm::Pose_& p, const builtin_interfaces::msg::dds_::Time_& stamp, StampedPose& out) {
  const auto& o = p.orientation();
  const auto& x = p.position();
  if (!finite(x.x()) || !finite(x.y()) || !finite(x.z()) || !finite(o.x()) || !finite(o.y()) || !finite(o.z()) ||
      !finite(o.w())) {
    return Reject::NonFinite;
  }
  const double norm = std::sqrt(o.x() * o.x() + o.y() * o.y() + o.z() * o.z() + o.w() * o.w());
  if (norm < 0.9 || norm > 1.1) return Reject::Invalid;
  if (stamp.sec() < 0 || stamp.nanosec() >= 1000000000u) return Reject::Invalid;
  out.pose.position = {x.x(), x.y()};
  out.pose.heading = yawOf(o.x(), o.y(), o.z(), o.w());
  out.stamp_ns = static_cast<std::int64_t>(stamp.sec()) * 1000000000 + static_cast<std::int64_t>(stamp.nanosec());
  return Reject::None;
}

void toPose(const StampedPose& p, gm::Pose_& out, builtin_interfaces::msg::dds_::Time_& stamp) {
  out.position().x(p.pose.position.x);
  out.position().y(p.pose.position.y);
  out.position().z(0.0);
  const Quaternion q = quaternionOfYaw(p.pose.heading);
  out.orientation().x(q.x);
  out.orientation().y(q.y);
  out.orientation().z(q.z);
  out.orientation().w(q.w);
  stamp.sec(static_cast<std::int32_t>(p.stamp_ns / 1000000000));
  stamp.nanosec(static_cast<std::uint32_t>(p.stamp_ns % 1000000000));
}

}  // namespace

fdds::DataWriterQos writerQos(Profile profile) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  applyProfile(q, profile);
  q.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  return q;
}

fdds::DataReaderQos readerQos(Profile profile) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  applyProfile(q, profile);
  return q;
}

Reject fromMsg(const gm::PoseStamped_& m, StampedPose& out) { return fromPose(m.pose(), m.header().stamp(), out); }

Reject fromMsg(const nav_msgs::msg::dds_::Odometry_& m, StampedPose& out) {
  return fromPose(m.pose().pose(), m.header().stamp(), out);
}

void toMsg(const StampedPose& p, const std::string& frame_id, gm::PoseStamped_& out) {
  out.header().frame_id(frame_id);
  toPose(p, out.pose(), out.header().stamp());
}

void toMsg(const StampedPose& p, const BaseCommand& body, const std::string& frame_id,
           const std::string& child_frame_id, nav_msgs::msg::dds_::Odometry_& out) {
  out.header().frame_id(frame_id);
  out.child_frame_id(child_frame_id);
  toPose(p, out.pose().pose(), out.header().stamp());
  toMsg(body, out.twist().twist());
}

void toMsg(const BaseCommand& c, gm::Twist_& out) {
  out.linear().x(c.vx);
  out.linear().y(c.vy);
  out.linear().z(0.0);
  out.angular().x(0.0);
  out.angular().y(0.0);
  out.angular().z(c.wz);
}

Reject fromMsg(const gm::Twist_& m, BaseCommand& out) {
  if (!finite(m.linear().x()) || !finite(m.linear().y()) || !finite(m.angular().z())) return Reject::NonFinite;
  out = {m.linear().x(), m.linear().y(), m.angular().z()};
  return Reject::None;
}

}  // namespace grf::dds::ros2
