// Round trips of every generated DDS type (idl/GrfTypes.idl) through the generated
// XPubSubType serialize/deserialize, key hashing of the keyed types, the behaviour of this
// fastddsgen 2.3.0 / fastcdr 1.0.26 pair on sequences over their bound, and the TypeObjects
// a ContentFilteredTopic needs.

#include "GrfTypes.h"
#include "GrfTypesPubSubTypes.h"
#include "GrfTypesTypeObject.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace msg = grf_msgs;

// ---- values ------------------------------------------------------------------------------------

std::uint64_t bitsOf(double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

// Doubles must survive bit for bit (trajectories are compared byte for byte).
#define EXPECT_SAME_DOUBLE(a, b) EXPECT_EQ(bitsOf(a), bitsOf(b)) << #a " = " << (a) << ", " #b " = " << (b)

// A distinct, awkward double for element i, field f: the first elements are special values
// (signed zero, subnormal, extremes, infinity), the rest are non-representable fractions
// with a sign and a per-field offset, so swapped fields or elements are caught.
double value(std::size_t i, int f) {
  static const double specials[] = {
      -0.0,
      std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::lowest(),
      std::numeric_limits<double>::epsilon(),
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::min(),
      1.0 / 3.0,
  };
  constexpr std::size_t kSpecials = sizeof specials / sizeof specials[0];
  if (i < kSpecials) {
    return specials[(i + static_cast<std::size_t>(f)) % kSpecials];
  }
  const double sign = ((i + static_cast<std::size_t>(f)) % 2 == 0) ? 1.0 : -1.0;
  return sign * (static_cast<double>(i) * 0.7310585786300049 + static_cast<double>(f) * 1.0e-7);
}

msg::Segment segment(std::size_t i) {
  msg::Segment s;
  s.ax(value(i, 0));
  s.ay(value(i, 1));
  s.bx(value(i, 2));
  s.by(value(i, 3));
  s.line(i % 3 == 1);  // both values, and not the default on every element
  return s;
}

msg::Circle circle(std::size_t i) {
  msg::Circle c;
  c.cx(value(i, 4));
  c.cy(value(i, 5));
  c.radius(value(i, 6));
  return c;
}

msg::Neighbour neighbour(std::size_t i) {
  msg::Neighbour n;
  n.id(static_cast<std::uint32_t>(1000 + i));
  n.group(static_cast<std::uint32_t>(i % 7));
  n.rx(value(i, 7));
  n.ry(value(i, 8));
  n.rvx(value(i, 9));
  n.rvy(value(i, 10));
  n.message_size(static_cast<std::uint32_t>(i % (msg::MAX_CONTROLLER_MESSAGE + 1)));
  return n;
}

// A text of exactly n characters, YAML-looking, lines numbered so any shift shows.
std::string text(std::size_t n, const std::string& prefix) {
  std::string s;
  s.reserve(n + 64);
  for (std::size_t line = 0; s.size() < n; ++line) {
    s += prefix + std::to_string(line) + ": " + std::to_string(static_cast<double>(line) * 0.1) + "\n";
  }
  s.resize(n);
  return s;
}

// ---- samples with every field set and every sequence and string at its bound -------------------

std::unique_ptr<msg::WorldInfo> makeWorldInfo() {
  auto w = std::make_unique<msg::WorldInfo>();  // ~66 KB: keep it off the stack
  w->arena_half_width(value(20, 11));
  for (std::size_t i = 0; i < msg::MAX_ARENA_SEGMENTS; ++i) {
    w->segments().push_back(segment(i));
  }
  for (std::size_t i = 0; i < msg::MAX_ARENA_CIRCLES; ++i) {
    w->circles().push_back(circle(i));
  }
  w->scenario_yaml(text(msg::MAX_SCENARIO_YAML, "model.param_"));
  w->run_id(text(msg::MAX_RUN_ID, "run-"));
  w->seed(0xFEDCBA9876543210ULL);
  w->mode(msg::RealTime);
  w->robot_count(std::numeric_limits<std::uint32_t>::max());
  w->group_count(msg::MAX_GROUPS);
  w->paused(true);
  for (std::uint32_t i = 0; i < msg::MAX_ROBOTS; ++i) w->halted().push_back(i);
  return w;
}

msg::OperatorCommand makeOperatorCommand() {
  msg::OperatorCommand c;
  c.request(std::numeric_limits<std::uint64_t>::max() - 2);
  c.action(msg::ActionRelease);
  c.robot_id(0xFFFFFFFDu);
  c.run_id(text(msg::MAX_RUN_ID, "run-"));
  c.issuer(text(msg::MAX_ISSUER, "monitor-"));
  return c;
}

msg::Sensing makeSensing(std::uint32_t id) {
  msg::Sensing s;
  s.robot_id(id);
  s.step(std::numeric_limits<std::uint64_t>::max() - 1);
  s.vx(value(30, 12));
  s.vy(value(31, 13));
  s.x(value(32, 17));
  s.y(value(33, 18));
  for (std::size_t i = 0; i < msg::MAX_NEIGHBOURS; ++i) {
    s.neighbours().push_back(neighbour(i));
  }
  for (std::size_t k = 0; k < msg::MAX_SENSED_MESSAGES; ++k) s.messages().push_back(value(k, 20));
  for (std::size_t i = 0; i < msg::MAX_SENSED_SEGMENTS; ++i) {
    s.segments().push_back(segment(i + 100));
  }
  for (std::size_t i = 0; i < msg::MAX_SENSED_CIRCLES; ++i) {
    s.circles().push_back(circle(i + 200));
  }
  return s;
}

msg::VelocityCommand makeCommand(std::uint32_t id) {
  msg::VelocityCommand c;
  c.robot_id(id);
  c.step(0x0123456789ABCDEFULL);
  c.vx(value(40, 14));
  c.vy(value(2, 15));
  for (std::size_t k = 0; k < msg::MAX_CONTROLLER_MESSAGE; ++k) c.message().push_back(value(k, 19));
  return c;
}

msg::RobotState makeState(std::uint32_t id) {
  msg::RobotState r;
  r.id(id);
  r.group(31);
  r.x(value(50, 16));
  r.y(value(51, 17));
  r.vx(value(3, 18));
  r.vy(value(0, 19));
  r.step(987654321012345ULL);
  r.stamp_ns(std::numeric_limits<std::int64_t>::min() + 7);
  return r;
}

msg::SwarmMetrics makeMetrics() {
  msg::SwarmMetrics m;
  m.step(4242424242424242ULL);
  m.clusters(17);
  m.cohesion(value(60, 20));
  m.velocity_error(value(61, 21));
  m.collisions(0xFFFFFFFF00000001ULL);
  for (std::size_t g = 0; g < msg::MAX_GROUPS; ++g) {
    m.group_clusters().push_back(static_cast<std::uint32_t>(3 * g + 1));
    m.group_cohesion().push_back(value(g, 22));
    m.group_velocity_error().push_back(value(g, 23));
  }
  return m;
}

msg::AgentStatus makeStatus(std::uint32_t id) {
  msg::AgentStatus a;
  a.id(id);
  a.group(5);
  a.state(msg::Stale);
  a.last_step(123456789ULL);
  a.sampler_mean_us(value(70, 24));
  a.sampler_max_us(value(71, 25));
  a.samples_received(0x1000000000000001ULL);
  a.samples_rejected(0x2000000000000002ULL);
  a.rejected_nan(0x3000000000000003ULL);
  a.rejected_unknown_group(0x4000000000000004ULL);
  a.rejected_oversize(0x5000000000000005ULL);
  a.rejected_stale_step(0x6000000000000006ULL);
  a.rejected_duplicate(0x7000000000000007ULL);
  a.rejected_unknown_id(0x8000000000000008ULL);
  a.commands_published(0x9000000000000009ULL);
  a.states_published(0xA00000000000000AULL);
  a.peer_received(0xB00000000000000BULL);
  a.peer_outside_box(0xC00000000000000CULL);
  a.peer_in_range(0xD00000000000000DULL);
  a.source(msg::SourcePeer);
  return a;
}

// ---- field-by-field comparison ------------------------------------------------------------------

void expectEqual(const msg::Segment& a, const msg::Segment& b) {
  EXPECT_SAME_DOUBLE(a.ax(), b.ax());
  EXPECT_SAME_DOUBLE(a.ay(), b.ay());
  EXPECT_SAME_DOUBLE(a.bx(), b.bx());
  EXPECT_SAME_DOUBLE(a.by(), b.by());
  EXPECT_EQ(a.line(), b.line());
}

void expectEqual(const msg::Circle& a, const msg::Circle& b) {
  EXPECT_SAME_DOUBLE(a.cx(), b.cx());
  EXPECT_SAME_DOUBLE(a.cy(), b.cy());
  EXPECT_SAME_DOUBLE(a.radius(), b.radius());
}

void expectEqual(const msg::Neighbour& a, const msg::Neighbour& b) {
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.group(), b.group());
  EXPECT_SAME_DOUBLE(a.rx(), b.rx());
  EXPECT_SAME_DOUBLE(a.ry(), b.ry());
  EXPECT_SAME_DOUBLE(a.rvx(), b.rvx());
  EXPECT_SAME_DOUBLE(a.rvy(), b.rvy());
  EXPECT_EQ(a.message_size(), b.message_size());
}

template <class T>
void expectEqualSeq(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(std::string(what) + "[" + std::to_string(i) + "]");
    expectEqual(a[i], b[i]);
    EXPECT_TRUE(a[i] == b[i]);
  }
}

void expectEqualDoubles(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(std::string(what) + "[" + std::to_string(i) + "]");
    EXPECT_SAME_DOUBLE(a[i], b[i]);
  }
}

void expectEqual(const msg::WorldInfo& a, const msg::WorldInfo& b) {
  EXPECT_SAME_DOUBLE(a.arena_half_width(), b.arena_half_width());
  expectEqualSeq(a.segments(), b.segments(), "segments");
  expectEqualSeq(a.circles(), b.circles(), "circles");
  EXPECT_EQ(a.scenario_yaml().size(), b.scenario_yaml().size());
  EXPECT_EQ(a.scenario_yaml().to_string(), b.scenario_yaml().to_string());
  EXPECT_EQ(a.run_id().to_string(), b.run_id().to_string());
  EXPECT_EQ(a.seed(), b.seed());
  EXPECT_EQ(a.mode(), b.mode());
  EXPECT_EQ(a.robot_count(), b.robot_count());
  EXPECT_EQ(a.group_count(), b.group_count());
}

void expectEqual(const msg::Sensing& a, const msg::Sensing& b) {
  EXPECT_EQ(a.robot_id(), b.robot_id());
  EXPECT_EQ(a.step(), b.step());
  EXPECT_SAME_DOUBLE(a.vx(), b.vx());
  EXPECT_SAME_DOUBLE(a.vy(), b.vy());
  EXPECT_SAME_DOUBLE(a.x(), b.x());
  EXPECT_SAME_DOUBLE(a.y(), b.y());
  expectEqualSeq(a.neighbours(), b.neighbours(), "neighbours");
  expectEqualDoubles(a.messages(), b.messages(), "messages");
  expectEqualSeq(a.segments(), b.segments(), "segments");
  expectEqualSeq(a.circles(), b.circles(), "circles");
}

void expectEqual(const msg::VelocityCommand& a, const msg::VelocityCommand& b) {
  EXPECT_EQ(a.robot_id(), b.robot_id());
  EXPECT_EQ(a.step(), b.step());
  EXPECT_SAME_DOUBLE(a.vx(), b.vx());
  EXPECT_SAME_DOUBLE(a.vy(), b.vy());
  expectEqualDoubles(a.message(), b.message(), "message");
}

void expectEqual(const msg::RobotState& a, const msg::RobotState& b) {
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.group(), b.group());
  EXPECT_SAME_DOUBLE(a.x(), b.x());
  EXPECT_SAME_DOUBLE(a.y(), b.y());
  EXPECT_SAME_DOUBLE(a.vx(), b.vx());
  EXPECT_SAME_DOUBLE(a.vy(), b.vy());
  EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.stamp_ns(), b.stamp_ns());
}

void expectEqual(const msg::SwarmMetrics& a, const msg::SwarmMetrics& b) {
  EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.clusters(), b.clusters());
  EXPECT_SAME_DOUBLE(a.cohesion(), b.cohesion());
  EXPECT_SAME_DOUBLE(a.velocity_error(), b.velocity_error());
  EXPECT_EQ(a.collisions(), b.collisions());
  EXPECT_EQ(a.group_clusters(), b.group_clusters());
  expectEqualDoubles(a.group_cohesion(), b.group_cohesion(), "group_cohesion");
  expectEqualDoubles(a.group_velocity_error(), b.group_velocity_error(), "group_velocity_error");
}

void expectEqual(const msg::AgentStatus& a, const msg::AgentStatus& b) {
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.group(), b.group());
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(a.last_step(), b.last_step());
  EXPECT_SAME_DOUBLE(a.sampler_mean_us(), b.sampler_mean_us());
  EXPECT_SAME_DOUBLE(a.sampler_max_us(), b.sampler_max_us());
  EXPECT_EQ(a.samples_received(), b.samples_received());
  EXPECT_EQ(a.samples_rejected(), b.samples_rejected());
  EXPECT_EQ(a.rejected_nan(), b.rejected_nan());
  EXPECT_EQ(a.rejected_unknown_group(), b.rejected_unknown_group());
  EXPECT_EQ(a.rejected_oversize(), b.rejected_oversize());
  EXPECT_EQ(a.rejected_stale_step(), b.rejected_stale_step());
  EXPECT_EQ(a.rejected_duplicate(), b.rejected_duplicate());
  EXPECT_EQ(a.rejected_unknown_id(), b.rejected_unknown_id());
  EXPECT_EQ(a.commands_published(), b.commands_published());
  EXPECT_EQ(a.states_published(), b.states_published());
  EXPECT_EQ(a.peer_received(), b.peer_received());
  EXPECT_EQ(a.peer_outside_box(), b.peer_outside_box());
  EXPECT_EQ(a.peer_in_range(), b.peer_in_range());
  EXPECT_EQ(a.source(), b.source());
}

// ---- serialization helpers ----------------------------------------------------------------------

// Serializes `in` into a payload sized by the type's own size provider (what a DataWriter
// asks for), checks the length, deserializes into `out`.
template <class PubSub>
void roundTrip(typename PubSub::type& in, typename PubSub::type& out) {
  PubSub ps;
  const std::uint32_t size = ps.getSerializedSizeProvider(&in)();
  SerializedPayload_t payload(size);
  ASSERT_TRUE(ps.serialize(&in, &payload));
  EXPECT_EQ(payload.length, size);
  ASSERT_TRUE(ps.deserialize(&payload, &out));
}

// Serializes into a payload of the type's maximum size (m_typeSize: what a preallocated
// writer or reader pool holds); returns what serialize returned.
template <class PubSub>
bool serializeIntoMaxPayload(typename PubSub::type& in) {
  PubSub ps;
  SerializedPayload_t payload(ps.m_typeSize);
  return ps.serialize(&in, &payload);
}

template <class PubSub>
InstanceHandle_t keyOf(typename PubSub::type& sample, bool force_md5 = false) {
  PubSub ps;
  InstanceHandle_t handle;
  EXPECT_TRUE(ps.getKey(&sample, &handle, force_md5));
  return handle;
}

// ---- round trips --------------------------------------------------------------------------------

TEST(IdlRoundTrip, WorldInfo) {
  auto in = makeWorldInfo();
  ASSERT_EQ(in->scenario_yaml().size(), msg::MAX_SCENARIO_YAML);
  ASSERT_EQ(in->run_id().size(), msg::MAX_RUN_ID);
  auto out = std::make_unique<msg::WorldInfo>();
  ASSERT_FALSE(*in == *out);
  roundTrip<msg::WorldInfoPubSubType>(*in, *out);
  expectEqual(*in, *out);
  EXPECT_TRUE(*in == *out);
  // Everything at its bound fits the type's maximum size exactly.
  EXPECT_TRUE(serializeIntoMaxPayload<msg::WorldInfoPubSubType>(*in));
}

TEST(IdlRoundTrip, OperatorCommand) {
  const msg::OperatorCommand in = makeOperatorCommand();
  ASSERT_EQ(in.issuer().size(), msg::MAX_ISSUER);
  msg::OperatorCommand out;
  ASSERT_FALSE(in == out);
  msg::OperatorCommand copy = in;
  roundTrip<msg::OperatorCommandPubSubType>(copy, out);
  EXPECT_TRUE(in == out);
  EXPECT_EQ(out.action(), msg::ActionRelease);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::OperatorCommandPubSubType>(copy));
}

TEST(IdlRoundTrip, Sensing) {
  auto in = makeSensing(0xFFFFFFFEu);
  msg::Sensing out;
  ASSERT_FALSE(in == out);
  roundTrip<msg::SensingPubSubType>(in, out);
  expectEqual(in, out);
  EXPECT_TRUE(in == out);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::SensingPubSubType>(in));
}

TEST(IdlRoundTrip, VelocityCommand) {
  auto in = makeCommand(7);
  msg::VelocityCommand out;
  ASSERT_FALSE(in == out);
  roundTrip<msg::VelocityCommandPubSubType>(in, out);
  expectEqual(in, out);
  EXPECT_TRUE(in == out);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::VelocityCommandPubSubType>(in));
}

TEST(IdlRoundTrip, RobotState) {
  auto in = makeState(12);
  msg::RobotState out;
  ASSERT_FALSE(in == out);
  roundTrip<msg::RobotStatePubSubType>(in, out);
  expectEqual(in, out);
  EXPECT_TRUE(in == out);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::RobotStatePubSubType>(in));
}

TEST(IdlRoundTrip, SwarmMetrics) {
  auto in = makeMetrics();
  msg::SwarmMetrics out;
  ASSERT_FALSE(in == out);
  roundTrip<msg::SwarmMetricsPubSubType>(in, out);
  expectEqual(in, out);
  EXPECT_TRUE(in == out);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::SwarmMetricsPubSubType>(in));
}

TEST(IdlRoundTrip, AgentStatus) {
  auto in = makeStatus(3);
  msg::AgentStatus out;
  ASSERT_FALSE(in == out);
  roundTrip<msg::AgentStatusPubSubType>(in, out);
  expectEqual(in, out);
  EXPECT_TRUE(in == out);
  EXPECT_TRUE(serializeIntoMaxPayload<msg::AgentStatusPubSubType>(in));
}

TEST(IdlRoundTrip, EmptySequencesAndEveryEnumValue) {
  for (auto mode : {msg::LockStep, msg::RealTime}) {
    msg::WorldInfo in;  // default: empty sequences and strings
    in.mode(mode);
    auto out = std::make_unique<msg::WorldInfo>();
    out->mode(mode == msg::LockStep ? msg::RealTime : msg::LockStep);
    out->segments().push_back(segment(1));
    roundTrip<msg::WorldInfoPubSubType>(in, *out);
    expectEqual(in, *out);
  }
  for (auto state : {msg::Starting, msg::Running, msg::Stale, msg::Stopping}) {
    auto in = makeStatus(1);
    in.state(state);
    msg::AgentStatus out;
    roundTrip<msg::AgentStatusPubSubType>(in, out);
    EXPECT_EQ(out.state(), state);
  }
  msg::Sensing in;
  in.robot_id(4);
  auto out = makeSensing(9);  // deserializing must clear, not append
  roundTrip<msg::SensingPubSubType>(in, out);
  expectEqual(in, out);
}

// NaN is not rejected by the wire: it arrives bit for bit, so the agent must check (rejected_nan).
TEST(IdlRoundTrip, NanArrivesBitExact) {
  auto in = makeCommand(2);
  in.vx(std::numeric_limits<double>::quiet_NaN());
  in.vy(-std::numeric_limits<double>::signaling_NaN());
  msg::VelocityCommand out;
  roundTrip<msg::VelocityCommandPubSubType>(in, out);
  EXPECT_SAME_DOUBLE(in.vx(), out.vx());
  EXPECT_SAME_DOUBLE(in.vy(), out.vy());
}

TEST(IdlTypes, NamesEnumsAndMaxSizes) {
  EXPECT_STREQ(msg::WorldInfoPubSubType().getName(), "grf_msgs::WorldInfo");
  EXPECT_STREQ(msg::SensingPubSubType().getName(), "grf_msgs::Sensing");
  EXPECT_STREQ(msg::VelocityCommandPubSubType().getName(), "grf_msgs::VelocityCommand");
  EXPECT_STREQ(msg::RobotStatePubSubType().getName(), "grf_msgs::RobotState");
  EXPECT_STREQ(msg::SwarmMetricsPubSubType().getName(), "grf_msgs::SwarmMetrics");
  EXPECT_STREQ(msg::AgentStatusPubSubType().getName(), "grf_msgs::AgentStatus");

  EXPECT_EQ(static_cast<std::uint32_t>(msg::LockStep), 0u);
  EXPECT_EQ(static_cast<std::uint32_t>(msg::RealTime), 1u);
  EXPECT_EQ(static_cast<std::uint32_t>(msg::Starting), 0u);
  EXPECT_EQ(static_cast<std::uint32_t>(msg::Running), 1u);
  EXPECT_EQ(static_cast<std::uint32_t>(msg::Stale), 2u);
  EXPECT_EQ(static_cast<std::uint32_t>(msg::Stopping), 3u);

  // Maximum serialized sizes (encapsulation included): what the payload pools preallocate.
  const std::uint32_t world = msg::WorldInfoPubSubType().m_typeSize;
  const std::uint32_t sensing = msg::SensingPubSubType().m_typeSize;
  std::cout << "max serialized size: WorldInfo " << world << ", Sensing " << sensing << ", VelocityCommand "
            << msg::VelocityCommandPubSubType().m_typeSize << ", RobotState " << msg::RobotStatePubSubType().m_typeSize
            << ", SwarmMetrics " << msg::SwarmMetricsPubSubType().m_typeSize << ", AgentStatus "
            << msg::AgentStatusPubSubType().m_typeSize << " bytes\n";
  EXPECT_GT(world, msg::MAX_SCENARIO_YAML);  // WorldInfo needs fragmentation (> 64 KiB)
  EXPECT_LT(sensing, 64u * 1024u);           // a Sensing sample fits one datagram
}

// ---- keys ---------------------------------------------------------------------------------------

template <class PubSub, class Make>
void checkKeys(Make make) {
  ASSERT_TRUE(PubSub().m_isGetKeyDefined);
  auto a = make(1);
  auto b = make(2);
  auto c = make(256);       // differs from 1 only in another byte
  auto d = make(1u << 24);  // and in the top byte
  auto a2 = make(1);
  const auto ka = keyOf<PubSub>(a);
  EXPECT_NE(ka, keyOf<PubSub>(b));
  EXPECT_NE(ka, keyOf<PubSub>(c));
  EXPECT_NE(ka, keyOf<PubSub>(d));
  EXPECT_NE(keyOf<PubSub>(b), keyOf<PubSub>(c));
  EXPECT_EQ(ka, keyOf<PubSub>(a2));
  EXPECT_TRUE(ka.isDefined());
  // With MD5 forced the handles still differ by id and agree for the same id.
  EXPECT_NE(keyOf<PubSub>(a, true), keyOf<PubSub>(b, true));
  EXPECT_EQ(keyOf<PubSub>(a, true), keyOf<PubSub>(a2, true));
}

TEST(IdlKeys, SensingKeyIsRobotId) {
  checkKeys<msg::SensingPubSubType>([](std::uint32_t id) { return makeSensing(id); });
  auto a = makeSensing(5);
  auto b = msg::Sensing();
  b.robot_id(5);
  EXPECT_EQ(keyOf<msg::SensingPubSubType>(a), keyOf<msg::SensingPubSubType>(b));
}

TEST(IdlKeys, VelocityCommandKeyIsRobotId) {
  checkKeys<msg::VelocityCommandPubSubType>([](std::uint32_t id) { return makeCommand(id); });
  auto a = makeCommand(5);
  auto b = msg::VelocityCommand();
  b.robot_id(5);
  EXPECT_EQ(keyOf<msg::VelocityCommandPubSubType>(a), keyOf<msg::VelocityCommandPubSubType>(b));
}

TEST(IdlKeys, RobotStateKeyIsId) {
  checkKeys<msg::RobotStatePubSubType>([](std::uint32_t id) { return makeState(id); });
  auto a = makeState(5);
  auto b = msg::RobotState();
  b.id(5);
  EXPECT_EQ(keyOf<msg::RobotStatePubSubType>(a), keyOf<msg::RobotStatePubSubType>(b));
}

TEST(IdlKeys, AgentStatusKeyIsId) {
  checkKeys<msg::AgentStatusPubSubType>([](std::uint32_t id) { return makeStatus(id); });
  auto a = makeStatus(5);
  auto b = msg::AgentStatus();
  b.id(5);
  EXPECT_EQ(keyOf<msg::AgentStatusPubSubType>(a), keyOf<msg::AgentStatusPubSubType>(b));
}

TEST(IdlKeys, UnkeyedTypesHaveNoKey) {
  InstanceHandle_t handle;
  msg::WorldInfoPubSubType world_type;
  auto world = makeWorldInfo();
  EXPECT_FALSE(world_type.m_isGetKeyDefined);
  EXPECT_FALSE(world_type.getKey(world.get(), &handle));
  msg::SwarmMetricsPubSubType metrics_type;
  auto metrics = makeMetrics();
  EXPECT_FALSE(metrics_type.m_isGetKeyDefined);
  EXPECT_FALSE(metrics_type.getKey(&metrics, &handle));
}

// ---- bounds -------------------------------------------------------------------------------------
//
// What fastddsgen 2.3.0 + fastcdr 1.0.26 do with a bounded sequence one over its bound:
// the generated serialize() writes std::vector with no bound check, and deserialize() reads
// whatever length is on the wire. The bound only exists as a byte budget: m_typeSize, the
// maximum serialized size, computed with every sequence and string at its bound. Serializing
// into a buffer of that size throws eprosima::fastcdr::exception::NotEnoughMemoryException
// from the generated T::serialize(Cdr&), which XPubSubType::serialize catches and turns into
// `false`. A payload sized by getSerializedSizeProvider (the actual size) always fits, so an
// oversize sequence is then serialized and deserialized without complaint: writers must check
// bounds before writing and readers must check them on receipt (rejected_oversize).

// `sample` is at its bound everywhere except one sequence, which holds bound + 1 elements.
template <class PubSub>
void checkOversize(typename PubSub::type& sample, std::size_t new_size, const char* name,
                   const std::function<std::size_t(const typename PubSub::type&)>& size_of) {
  SCOPED_TRACE(name);
  ASSERT_EQ(size_of(sample), new_size);

  // 1. Not enforced by serialization into a payload of the sample's own size.
  PubSub ps;
  const std::uint32_t size = ps.getSerializedSizeProvider(&sample)();
  EXPECT_GT(size, ps.m_typeSize);
  SerializedPayload_t payload(size);
  EXPECT_TRUE(ps.serialize(&sample, &payload));
  // ...nor by deserialization: the reader gets bound + 1 elements.
  auto out = std::unique_ptr<typename PubSub::type>(static_cast<typename PubSub::type*>(ps.createData()));
  EXPECT_TRUE(ps.deserialize(&payload, out.get()));
  EXPECT_EQ(size_of(*out), new_size);
  ps.deleteData(out.release());

  // 2. Rejected when the payload is the type's maximum size: serialize returns false.
  EXPECT_FALSE(serializeIntoMaxPayload<PubSub>(sample));

  // 3. Underneath: the generated serialize(Cdr&) throws fastcdr's NotEnoughMemoryException.
  std::vector<char> raw(ps.m_typeSize);
  eprosima::fastcdr::FastBuffer buffer(raw.data(), raw.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  EXPECT_THROW(sample.serialize(cdr), eprosima::fastcdr::exception::NotEnoughMemoryException);
}

TEST(IdlBounds, SensingSequencesOneOverBound) {
  {
    auto s = makeSensing(1);
    s.neighbours().push_back(neighbour(999));
    checkOversize<msg::SensingPubSubType>(s, msg::MAX_NEIGHBOURS + 1, "neighbours",
                                          [](const msg::Sensing& x) { return x.neighbours().size(); });
  }
  {
    auto s = makeSensing(1);
    s.messages().push_back(0.5);
    checkOversize<msg::SensingPubSubType>(s, msg::MAX_SENSED_MESSAGES + 1, "messages",
                                          [](const msg::Sensing& x) { return x.messages().size(); });
  }
  {
    auto s = makeSensing(1);
    s.segments().push_back(segment(999));
    checkOversize<msg::SensingPubSubType>(s, msg::MAX_SENSED_SEGMENTS + 1, "segments",
                                          [](const msg::Sensing& x) { return x.segments().size(); });
  }
  {
    auto s = makeSensing(1);
    s.circles().push_back(circle(999));
    checkOversize<msg::SensingPubSubType>(s, msg::MAX_SENSED_CIRCLES + 1, "circles",
                                          [](const msg::Sensing& x) { return x.circles().size(); });
  }
}

TEST(IdlBounds, WorldInfoSequencesOneOverBound) {
  {
    auto w = makeWorldInfo();
    w->segments().push_back(segment(999));
    checkOversize<msg::WorldInfoPubSubType>(*w, msg::MAX_ARENA_SEGMENTS + 1, "segments",
                                            [](const msg::WorldInfo& x) { return x.segments().size(); });
  }
  {
    auto w = makeWorldInfo();
    w->circles().push_back(circle(999));
    checkOversize<msg::WorldInfoPubSubType>(*w, msg::MAX_ARENA_CIRCLES + 1, "circles",
                                            [](const msg::WorldInfo& x) { return x.circles().size(); });
  }
  {
    auto w = makeWorldInfo();
    w->halted().push_back(0);
    checkOversize<msg::WorldInfoPubSubType>(*w, msg::MAX_ROBOTS + 1, "halted",
                                            [](const msg::WorldInfo& x) { return x.halted().size(); });
  }
}

TEST(IdlBounds, SwarmMetricsSequencesOneOverBound) {
  {
    auto m = makeMetrics();
    m.group_clusters().push_back(1);
    checkOversize<msg::SwarmMetricsPubSubType>(m, msg::MAX_GROUPS + 1, "group_clusters",
                                               [](const msg::SwarmMetrics& x) { return x.group_clusters().size(); });
  }
  {
    auto m = makeMetrics();
    m.group_cohesion().push_back(1.0);
    checkOversize<msg::SwarmMetricsPubSubType>(m, msg::MAX_GROUPS + 1, "group_cohesion",
                                               [](const msg::SwarmMetrics& x) { return x.group_cohesion().size(); });
  }
  {
    auto m = makeMetrics();
    m.group_velocity_error().push_back(1.0);
    checkOversize<msg::SwarmMetricsPubSubType>(
        m, msg::MAX_GROUPS + 1, "group_velocity_error",
        [](const msg::SwarmMetrics& x) { return x.group_velocity_error().size(); });
  }
}

// Bounded strings are fastrtps::fixed_string<N>: a longer value is silently truncated to N
// characters when assigned, so the publisher must check the scenario's length itself.
TEST(IdlBounds, BoundedStringsTruncateOnAssignment) {
  auto w = std::make_unique<msg::WorldInfo>();
  const std::string long_yaml = text(msg::MAX_SCENARIO_YAML + 10, "k");
  w->scenario_yaml(long_yaml);
  EXPECT_EQ(w->scenario_yaml().size(), msg::MAX_SCENARIO_YAML);
  EXPECT_EQ(w->scenario_yaml().to_string(), long_yaml.substr(0, msg::MAX_SCENARIO_YAML));
  w->run_id(std::string(msg::MAX_RUN_ID + 1, 'r'));
  EXPECT_EQ(w->run_id().size(), msg::MAX_RUN_ID);
}

// ---- type objects (needed by ContentFilteredTopic) ---------------------------------------------

TEST(IdlTypeObject, RegisteredForEveryTopicType) {
  registerGrfTypesTypes();
  auto* factory = eprosima::fastrtps::types::TypeObjectFactory::get_instance();
  for (const char* name : {"grf_msgs::WorldInfo", "grf_msgs::Sensing", "grf_msgs::VelocityCommand",
                           "grf_msgs::RobotState", "grf_msgs::SwarmMetrics", "grf_msgs::AgentStatus"}) {
    SCOPED_TRACE(name);
    EXPECT_NE(factory->get_type_object(name, true), nullptr);
    EXPECT_NE(factory->get_type_object(name, false), nullptr);
    EXPECT_NE(factory->get_type_identifier(name, true), nullptr);
  }
}

// A malformed payload from the network is refused (deserialize returns false, Fast DDS drops
// the sample), never thrown through DataReader::take: fastddsgen 2.3.0's code caught only
// NotEnoughMemoryException (idl/catch_cdr_errors.cmake; fuzz/README.md, F1).
TEST(IdlMalformed, BadEncapsulationAndBadBooleanAreRefusedNotThrown) {
  msg::WorldInfo in;
  in.run_id("r");
  in.ended(true);
  msg::WorldInfoPubSubType ps;
  const std::uint32_t size = ps.getSerializedSizeProvider(&in)();
  SerializedPayload_t good(size);
  ASSERT_TRUE(ps.serialize(&in, &good));
  msg::WorldInfo out;
  {
    SerializedPayload_t bad(size);
    bad.length = good.length;
    std::memcpy(bad.data, good.data, good.length);
    bad.data[0] = 0x7f;  // the encapsulation's first byte must be 0
    bool ok = true;
    EXPECT_NO_THROW(ok = ps.deserialize(&bad, &out));
    EXPECT_FALSE(ok);
  }
  {
    SerializedPayload_t bad(size);
    bad.length = good.length;
    std::memcpy(bad.data, good.data, good.length);
    bad.data[1] = 0x55;  // no such encapsulation kind
    bool ok = true;
    EXPECT_NO_THROW(ok = ps.deserialize(&bad, &out));
    EXPECT_FALSE(ok);
  }
  {
    // A boolean byte other than 0 or 1: find the byte that changes with `ended`.
    msg::WorldInfo other = in;
    other.ended(false);
    SerializedPayload_t flipped(size);
    ASSERT_TRUE(ps.serialize(&other, &flipped));
    ASSERT_EQ(flipped.length, good.length);
    std::uint32_t at = good.length;
    for (std::uint32_t k = 0; k < good.length; ++k) {
      if (good.data[k] != flipped.data[k]) at = k;
    }
    ASSERT_LT(at, good.length);
    SerializedPayload_t bad(size);
    bad.length = good.length;
    std::memcpy(bad.data, good.data, good.length);
    bad.data[at] = 2;
    bool ok = true;
    EXPECT_NO_THROW(ok = ps.deserialize(&bad, &out));
    EXPECT_FALSE(ok);
  }
}

}  // namespace
