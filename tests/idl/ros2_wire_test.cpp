// The ROS 2 messages of idl/Ros2Types.idl byte for byte, against arrays written out by hand here,
// and the names and QoS under which a ROS 2 node (rmw_fastrtps) would send them.
//
// What ROS 2 puts on the wire, from its sources (ros2/rmw_fastrtps, ros2/rosidl_typesupport_fastrtps,
// ros2/rmw; read for this test, nothing copied):
// - Type name: rmw_fastrtps_cpp/src/type_support_common.hpp `_create_type_name`: the message
//   namespace ("geometry_msgs::msg", from the generated message_type_support_callbacks_t of
//   rosidl_typesupport_fastrtps_cpp/resource/msg__type_support.cpp.em), then "::dds_::", then the
//   message name and "_".
// - Topic name: rmw_fastrtps_shared_cpp/include/rmw_fastrtps_shared_cpp/names.hpp
//   `_create_topic_name(qos, ros_topic_prefix, topic_name)` = prefix + the fully qualified ROS name,
//   with ros_topic_prefix = "rt" (rmw_fastrtps_shared_cpp/src/namespace_prefix.cpp): /robot_3/cmd_vel
//   becomes rt/robot_3/cmd_vel (rmw_fastrtps_cpp/src/publisher.cpp passes the full name).
// - No keys and no type information: rmw_fastrtps_shared_cpp/src/TypeSupport.cpp sets
//   m_isGetKeyDefined = false, auto_fill_type_object(false), auto_fill_type_information(false).
// - Bytes: the same file serializes with fastcdr in DDS_CDR mode, host endianness, and a
//   CDR_LE/CDR_BE encapsulation; the generated cdr_serialize writes the fields in .msg order
//   (msg__type_support.cpp.em), strings as fastcdr does (uint32 length including the NUL, the
//   characters, the NUL). Alignment counts from the first byte after the 4-byte encapsulation.
// - QoS: rmw/include/rmw/qos_profiles.h: rmw_qos_profile_default is keep-last 10, reliable,
//   volatile; rmw_qos_profile_sensor_data keep-last 5, best-effort, volatile.

#include "Ros2Types.h"
#include "Ros2TypesPubSubTypes.h"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "grf/dds/ros2.hpp"
#include "grf/robot_interface.hpp"
#include "grf/ros_names.hpp"

namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace sm = std_msgs::msg::dds_;
namespace fdds = eprosima::fastdds::dds;

// A byte the test does not prescribe: CDR padding, whose value the standard leaves open (fastcdr
// skips it; Cyclone DDS writes zeros). Readers must ignore it (DeserializeIgnoresPaddingBytes).
constexpr int kPad = -1;

std::string hex(const std::vector<int>& bytes) {
  std::ostringstream out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i % 8 == 0) out << "\n  " << i << ":";
    if (bytes[i] == kPad) {
      out << " ..";
    } else {
      static const char* digits = "0123456789abcdef";
      out << ' ' << digits[(bytes[i] >> 4) & 0xf] << digits[bytes[i] & 0xf];
    }
  }
  return out.str();
}

// Serializes `msg` with the generated PubSubType into a payload whose bytes are first set to 0xEE
// (so that bytes the serializer never writes are visible), and returns the payload's bytes.
template <class PubSubType, class Msg>
std::vector<int> serialized(Msg msg) {
  PubSubType type;
  SerializedPayload_t payload(type.m_typeSize);
  std::memset(payload.data, 0xEE, payload.max_size);
  EXPECT_TRUE(type.serialize(&msg, &payload));
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  EXPECT_EQ(payload.length, type.getSerializedSizeProvider(&msg)()) << "the size the writer reserves";
  return std::vector<int>(payload.data, payload.data + payload.length);
}

// Expected bytes (kPad where any value is right) against the serialized ones.
void expectBytes(const std::vector<int>& expected, const std::vector<int>& actual) {
  ASSERT_EQ(actual.size(), expected.size()) << "expected" << hex(expected) << "\nactual" << hex(actual);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (expected[i] == kPad) continue;
    EXPECT_EQ(actual[i], expected[i]) << "byte " << i << "\nexpected" << hex(expected) << "\nactual" << hex(actual);
  }
}

// A payload holding `bytes`, padding set to `pad`.
SerializedPayload_t payloadOf(const std::vector<int>& bytes, unsigned char pad) {
  SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    payload.data[i] = bytes[i] == kPad ? pad : static_cast<unsigned char>(bytes[i]);
  }
  payload.length = static_cast<uint32_t>(bytes.size());
  return payload;
}

// The host's byte order is what fastcdr writes (DEFAULT_ENDIAN); the arrays below are little-endian.
#define REQUIRE_LITTLE_ENDIAN_HOST()                                           \
  if constexpr (std::endian::native != std::endian::little) {                  \
    GTEST_SKIP() << "the expected arrays are CDR_LE; this host writes CDR_BE"; \
  }

// ---- Twist ---------------------------------------------------------------------------------------

gm::Twist_ sampleTwist() {
  gm::Twist_ t;
  t.linear().x(1.5);
  t.linear().y(-2.0);
  t.linear().z(0.1);
  t.angular().x(0.0);
  t.angular().y(-0.75);
  t.angular().z(0.25);
  return t;
}

// Encapsulation CDR_LE (0x0001, options 0), then six doubles at offsets 0, 8, ... 40: no padding.
const std::vector<int> kTwistBytes = {
    0x00, 0x01, 0x00, 0x00,                          // encapsulation: CDR_LE, options 0
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf8, 0x3f,  // linear.x = 1.5 (0x3ff8000000000000)
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xc0,  // linear.y = -2.0 (0xc000000000000000)
    0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0x3f,  // linear.z = 0.1 (0x3fb999999999999a)
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // angular.x = 0.0
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xe8, 0xbf,  // angular.y = -0.75 (0xbfe8000000000000)
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xd0, 0x3f,  // angular.z = 0.25 (0x3fd0000000000000)
};

TEST(Ros2Wire, TwistBytes) {
  REQUIRE_LITTLE_ENDIAN_HOST();
  expectBytes(kTwistBytes, serialized<gm::Twist_PubSubType>(sampleTwist()));
  EXPECT_EQ(kTwistBytes.size(), 4u + 6u * 8u);
}

void expectTwist(const gm::Twist_& t) {
  EXPECT_EQ(t.linear().x(), 1.5);
  EXPECT_EQ(t.linear().y(), -2.0);
  EXPECT_EQ(t.linear().z(), 0.1);
  EXPECT_EQ(t.angular().x(), 0.0);
  EXPECT_EQ(t.angular().y(), -0.75);
  EXPECT_EQ(t.angular().z(), 0.25);
}

TEST(Ros2Wire, TwistFromHandWrittenBytes) {
  gm::Twist_PubSubType type;
  SerializedPayload_t payload = payloadOf(kTwistBytes, 0);
  gm::Twist_ t;
  ASSERT_TRUE(type.deserialize(&payload, &t));
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  expectTwist(t);
}

// A big-endian writer (another vendor, another host) says so in the encapsulation (0x0000): the
// reader swaps.
TEST(Ros2Wire, TwistFromBigEndianBytes) {
  const std::vector<int> be = {
      0x00, 0x00, 0x00, 0x00,                          // encapsulation: CDR_BE
      0x3f, 0xf8, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 1.5
      0xc0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // -2.0
      0x3f, 0xb9, 0x99, 0x99, 0x99, 0x99, 0x99, 0x9a,  // 0.1
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.0
      0xbf, 0xe8, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // -0.75
      0x3f, 0xd0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // 0.25
  };
  gm::Twist_PubSubType type;
  SerializedPayload_t payload = payloadOf(be, 0);
  gm::Twist_ t;
  ASSERT_TRUE(type.deserialize(&payload, &t));
  EXPECT_EQ(payload.encapsulation, CDR_BE);
  expectTwist(t);
}

// ---- PoseStamped ---------------------------------------------------------------------------------

gm::PoseStamped_ samplePose() {
  gm::PoseStamped_ p;
  p.header().stamp().sec(1700000000);
  p.header().stamp().nanosec(123456789);
  p.header().frame_id("world");
  p.pose().position().x(2.5);
  p.pose().position().y(-0.75);
  p.pose().position().z(0.0);
  p.pose().orientation().x(0.0);
  p.pose().orientation().y(0.0);
  p.pose().orientation().z(0.7071067811865476);
  p.pose().orientation().w(0.7071067811865476);
  return p;
}

// Offsets after the encapsulation: stamp.sec 0, stamp.nanosec 4, frame_id's length 8, its six
// bytes ("world" and the NUL) 12..17, padding 18..23 (a double aligns to 8), the seven doubles
// 24..79. 4 + 80 = 84 bytes.
const std::vector<int> kPoseBytes = {
    0x00, 0x01, 0x00, 0x00,                          // encapsulation: CDR_LE, options 0
    0x00, 0xf1, 0x53, 0x65,                          // header.stamp.sec = 1700000000 (0x6553f100)
    0x15, 0xcd, 0x5b, 0x07,                          // header.stamp.nanosec = 123456789 (0x075bcd15)
    0x06, 0x00, 0x00, 0x00,                          // header.frame_id: length 6, NUL included
    'w',  'o',  'r',  'l',  'd',  0x00,              // "world", NUL
    kPad, kPad, kPad, kPad, kPad, kPad,              // padding to offset 24
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x40,  // pose.position.x = 2.5 (0x4004000000000000)
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xe8, 0xbf,  // pose.position.y = -0.75
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // pose.position.z = 0
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // pose.orientation.x = 0
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // pose.orientation.y = 0
    0xcd, 0x3b, 0x7f, 0x66, 0x9e, 0xa0, 0xe6, 0x3f,  // pose.orientation.z = sqrt(1/2) (0x3fe6a09e667f3bcd)
    0xcd, 0x3b, 0x7f, 0x66, 0x9e, 0xa0, 0xe6, 0x3f,  // pose.orientation.w = sqrt(1/2)
};

TEST(Ros2Wire, PoseStampedBytes) {
  REQUIRE_LITTLE_ENDIAN_HOST();
  expectBytes(kPoseBytes, serialized<gm::PoseStamped_PubSubType>(samplePose()));
  EXPECT_EQ(kPoseBytes.size(), 84u);
}

void expectPose(const gm::PoseStamped_& p) {
  EXPECT_EQ(p.header().stamp().sec(), 1700000000);
  EXPECT_EQ(p.header().stamp().nanosec(), 123456789u);
  EXPECT_EQ(p.header().frame_id(), "world");
  EXPECT_EQ(p.pose().position().x(), 2.5);
  EXPECT_EQ(p.pose().position().y(), -0.75);
  EXPECT_EQ(p.pose().position().z(), 0.0);
  EXPECT_EQ(p.pose().orientation().x(), 0.0);
  EXPECT_EQ(p.pose().orientation().y(), 0.0);
  EXPECT_EQ(p.pose().orientation().z(), 0.7071067811865476);
  EXPECT_EQ(p.pose().orientation().w(), 0.7071067811865476);
}

// Whatever a writer puts in the padding (zeros, or stale bytes), the sample is the same.
TEST(Ros2Wire, DeserializeIgnoresPaddingBytes) {
  for (unsigned char pad : {0x00, 0xA5, 0xFF}) {
    SCOPED_TRACE(static_cast<int>(pad));
    gm::PoseStamped_PubSubType type;
    SerializedPayload_t payload = payloadOf(kPoseBytes, pad);
    gm::PoseStamped_ p;
    ASSERT_TRUE(type.deserialize(&payload, &p));
    expectPose(p);
  }
}

TEST(Ros2Wire, PoseStampedRoundTrip) {
  gm::PoseStamped_PubSubType type;
  gm::PoseStamped_ in = samplePose();
  SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&in, &payload));
  gm::PoseStamped_ out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  expectPose(out);
}

// The frame_id decides the padding: "map" ends at offset 16 (12 + 4 bytes), already aligned, so
// the doubles follow at once; an empty frame_id is its length (1) and the NUL, ending at 13, and
// 3 padding bytes bring the doubles to 16.
TEST(Ros2Wire, PaddingFollowsTheFrameIdLength) {
  REQUIRE_LITTLE_ENDIAN_HOST();
  gm::PoseStamped_ p = samplePose();
  p.header().frame_id("map");
  const std::vector<int> map = serialized<gm::PoseStamped_PubSubType>(p);
  ASSERT_EQ(map.size(), 4u + 16u + 56u);
  expectBytes({0x04, 0x00, 0x00, 0x00, 'm', 'a', 'p', 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x40},
              {map.begin() + 12, map.begin() + 28});

  p.header().frame_id("");
  const std::vector<int> empty = serialized<gm::PoseStamped_PubSubType>(p);
  ASSERT_EQ(empty.size(), 4u + 16u + 56u);  // length at 8, NUL at 12, padding 13..15
  expectBytes({0x01, 0x00, 0x00, 0x00, 0x00, kPad, kPad, kPad, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x40},
              {empty.begin() + 12, empty.begin() + 28});
}

// ---- Odometry (layout spot checks) ---------------------------------------------------------------

// header (stamp 0..7, frame_id "odom": length at 8, 5 bytes at 12..16), child_frame_id
// "base_link" (length at 20 after 3 padding bytes, 10 bytes 24..33), pose.pose at 40 (6 padding
// bytes), pose.covariance 96..383, twist.twist 384..431, twist.covariance 432..719: 4 + 720 bytes.
TEST(Ros2Wire, OdometryLayout) {
  REQUIRE_LITTLE_ENDIAN_HOST();
  nm::Odometry_ o;
  o.header().frame_id("odom");
  o.child_frame_id("base_link");
  o.pose().pose().position().x(2.5);
  o.pose().covariance()[0] = 0.25;
  o.pose().covariance()[35] = 1.5;
  o.twist().twist().linear().x(-0.75);
  o.twist().covariance()[35] = -2.0;
  const std::vector<int> b = serialized<nm::Odometry_PubSubType>(o);
  ASSERT_EQ(b.size(), 724u);
  const auto at = [&b](std::size_t offset, std::size_t n) {
    return std::vector<int>(b.begin() + 4 + static_cast<std::ptrdiff_t>(offset),
                            b.begin() + 4 + static_cast<std::ptrdiff_t>(offset + n));
  };
  expectBytes({0x05, 0x00, 0x00, 0x00, 'o', 'd', 'o', 'm', 0x00}, at(8, 9));
  expectBytes({0x0a, 0x00, 0x00, 0x00, 'b', 'a', 's', 'e', '_', 'l', 'i', 'n', 'k', 0x00}, at(20, 14));
  expectBytes({0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x40}, at(40, 8));   // pose.pose.position.x
  expectBytes({0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xd0, 0x3f}, at(96, 8));   // pose.covariance[0]
  expectBytes({0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf8, 0x3f}, at(376, 8));  // pose.covariance[35]
  expectBytes({0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xe8, 0xbf}, at(384, 8));  // twist.twist.linear.x
  expectBytes({0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xc0}, at(712, 8));  // twist.covariance[35]
}

// ---- names, keys, type information ---------------------------------------------------------------

// rmw_fastrtps's rule (type_support_common.hpp _create_type_name), written out.
std::string rmwTypeName(const std::string& message_namespace, const std::string& message_name) {
  return message_namespace + "::dds_::" + message_name + "_";
}

template <class PubSubType>
std::string nameOf() {
  PubSubType t;
  return t.getName();
}

TEST(Ros2Wire, TypeNamesAsRmwFastrtpsFormsThem) {
  EXPECT_EQ(nameOf<gm::Twist_PubSubType>(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(nameOf<gm::PoseStamped_PubSubType>(), "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_EQ(nameOf<nm::Odometry_PubSubType>(), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(nameOf<bi::Time_PubSubType>(), "builtin_interfaces::msg::dds_::Time_");
  EXPECT_EQ(nameOf<sm::Header_PubSubType>(), "std_msgs::msg::dds_::Header_");

  EXPECT_EQ(nameOf<gm::Twist_PubSubType>(), rmwTypeName("geometry_msgs::msg", "Twist"));
  EXPECT_EQ(nameOf<gm::Vector3_PubSubType>(), rmwTypeName("geometry_msgs::msg", "Vector3"));
  EXPECT_EQ(nameOf<gm::Point_PubSubType>(), rmwTypeName("geometry_msgs::msg", "Point"));
  EXPECT_EQ(nameOf<gm::Quaternion_PubSubType>(), rmwTypeName("geometry_msgs::msg", "Quaternion"));
  EXPECT_EQ(nameOf<gm::Pose_PubSubType>(), rmwTypeName("geometry_msgs::msg", "Pose"));
  EXPECT_EQ(nameOf<gm::PoseWithCovariance_PubSubType>(), rmwTypeName("geometry_msgs::msg", "PoseWithCovariance"));
  EXPECT_EQ(nameOf<gm::TwistWithCovariance_PubSubType>(), rmwTypeName("geometry_msgs::msg", "TwistWithCovariance"));
  EXPECT_EQ(nameOf<nm::Odometry_PubSubType>(), rmwTypeName("nav_msgs::msg", "Odometry"));
}

template <class PubSubType, class Msg>
void expectKeyless(Msg msg) {
  PubSubType type;
  SCOPED_TRACE(type.getName());
  EXPECT_FALSE(type.m_isGetKeyDefined);
  InstanceHandle_t handle;
  EXPECT_FALSE(type.getKey(&msg, &handle, false));
  EXPECT_FALSE(type.getKey(&msg, &handle, true));
  EXPECT_FALSE(handle.isDefined()) << "no instance handle: one instance per topic, as ROS 2's";
}

TEST(Ros2Wire, NoKeys) {
  expectKeyless<gm::Twist_PubSubType>(sampleTwist());
  expectKeyless<gm::PoseStamped_PubSubType>(samplePose());
  expectKeyless<nm::Odometry_PubSubType>(nm::Odometry_{});
  expectKeyless<bi::Time_PubSubType>(bi::Time_{});
  expectKeyless<sm::Header_PubSubType>(sm::Header_{});
}

// Generated without -typeobject: nothing for discovery to announce about the types (a ROS 2 node
// announces none either), so peers match them by name only.
TEST(Ros2Wire, NoTypeObjects) {
  auto* factory = eprosima::fastrtps::types::TypeObjectFactory::get_instance();
  for (const char* name : {"geometry_msgs::msg::dds_::Twist_", "geometry_msgs::msg::dds_::PoseStamped_",
                           "nav_msgs::msg::dds_::Odometry_", "std_msgs::msg::dds_::Header_"}) {
    EXPECT_EQ(factory->get_type_identifier(name, false), nullptr) << name;
    EXPECT_EQ(factory->get_type_identifier(name, true), nullptr) << name;
  }
}

// ---- topic names ---------------------------------------------------------------------------------

// rmw_fastrtps (names.hpp _create_topic_name): "rt" + the fully qualified ROS name.
std::string rmwTopicName(const std::string& fully_qualified) { return std::string("rt") + fully_qualified; }

TEST(Ros2Wire, TopicNamesAsRmwFastrtpsFormsThem) {
  grf::RobotParams r;  // namespace robot_{id}, topics pose and cmd_vel
  EXPECT_EQ(grf::ros::cmdTopic(r, 0), rmwTopicName("/robot_0/cmd_vel"));
  EXPECT_EQ(grf::ros::poseTopic(r, 0), rmwTopicName("/robot_0/pose"));
  EXPECT_EQ(grf::ros::cmdTopic(r, 0), "rt/robot_0/cmd_vel");
  EXPECT_EQ(grf::ros::poseTopic(r, 17), "rt/robot_17/pose");
  r.ros_namespace = "swarm/cf{id}";
  r.pose_topic = "odom";
  EXPECT_EQ(grf::ros::poseTopic(r, 4), rmwTopicName("/swarm/cf4/odom"));
  r.ros_namespace = "";
  EXPECT_EQ(grf::ros::cmdTopic(r, 4), rmwTopicName("/cmd_vel"));
  EXPECT_EQ(grf::ros::ddsTopic("/robot_2/", "/cmd_vel"), rmwTopicName("/robot_2/cmd_vel"));
}

// ---- QoS -----------------------------------------------------------------------------------------

TEST(Ros2Wire, QosProfilesAsRmwDefinesThem) {
  using grf::dds::ros2::Profile;
  const fdds::DataWriterQos w = grf::dds::ros2::writerQos(Profile::Default);
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 10);
  const fdds::DataReaderQos r = grf::dds::ros2::readerQos(Profile::SensorData);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(r.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(r.history().depth, 5);
  const fdds::DataReaderQos rd = grf::dds::ros2::readerQos(Profile::Default);
  EXPECT_EQ(rd.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(rd.history().depth, 10);
  const fdds::DataWriterQos ws = grf::dds::ros2::writerQos(Profile::SensorData);
  EXPECT_EQ(ws.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(ws.history().depth, 5);
}

}  // namespace
