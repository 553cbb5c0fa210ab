// fuzz_cdr: what a process does with a sample from the wire, for every topic type of
// idl/GrfTypes.idl and the ROS 2 messages of idl/Ros2Types.idl: the generated
// XPubSubType::deserialize (what Fast DDS's DataReader::take calls), the key (keyed types), the
// grf::dds::check* validator (common/dds/validate.hpp) against a small swarm, then, for an
// accepted sample, what the receiver does next (the converters of grf/dds/convert.hpp and
// grf/dds/ros2.hpp, the scenario of a WorldInfo as grf::dds::WorldFollower reads it).
//
// Input: the first byte selects the type (its value modulo the number of types, kTypes below),
// the rest is the SerializedPayload_t, encapsulation header included.
// Expected: deserialize returns false (too short, a bad encapsulation or boolean byte), a check rejects the sample, a
// WorldInfo's scenario YAML throws ScenarioError. A finding: any other exception, a crash, UB,
// a hang, or a broken invariant: an accepted sample serialises again within the type's maximum
// size (m_typeSize, what sizes the writers' payload pools) and the size provider's bound, and
// reads back to the same bytes.
//
// Also a finding: a Fast CDR exception escaping deserialize (DataReader::take would throw it: F1
// of fuzz/README.md, fixed by idl/catch_cdr_errors.cmake).
//
// `fuzz_cdr -grf_write_seeds=DIR` writes valid samples of every type to DIR (fuzz/corpus/fuzz_cdr).
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "GrfTypes.h"
#include "GrfTypesPubSubTypes.h"
#include "Ros2Types.h"
#include "Ros2TypesPubSubTypes.h"
#include "fuzz_support.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/dds/validate.hpp"
#include "grf/neighbourhood.hpp"
#include "grf/operator.hpp"
#include "grf/scenario.hpp"

namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using grf::dds::Reject;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace fs = std::filesystem;

// The swarm the samples are checked against: 6 robots in groups of 2, 3 and 1 (robot ids 0-1
// group 0, 2-4 group 1, 5 group 2); the receiving agent is robot kSelf.
const char* const kShapeScenario =
    "name: fuzz-shape\n"
    "steps: 100\n"
    "arena:\n"
    "  half_width: 2.0\n"
    "  obstacles:\n"
    "    - circle: {x: 0.5, y: -0.5, radius: 0.25}\n"
    "    - polygon: [[-1, -1], [-0.5, -1], [-0.5, -0.5]]\n"
    "groups:\n"
    "  sizes: [2, 3, 1]\n";
constexpr std::uint32_t kSelf = 1;

const grf::dds::SwarmShape& shape() {
  static const grf::dds::SwarmShape s = grf::dds::SwarmShape::of(grf::parseScenario(kShapeScenario, "fuzz-shape"));
  return s;
}

// The payload holds exactly `size` bytes: ASan sees any read past them.
void fill(SerializedPayload_t& p, const std::uint8_t* data, std::size_t size) {
  p.reserve(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(p.data, data, size);
  p.length = static_cast<std::uint32_t>(size);
}

// An accepted sample serialises within the type's bounds and reads back to the same bytes.
template <class T, class PubSub>
void checkRoundTrip(PubSub& type, T& sample, const char* name) {
  SerializedPayload_t first(type.m_typeSize);
  if (!type.serialize(&sample, &first)) {
    grf::fuzz::finding("%s: an accepted sample does not serialise within the type's maximum size (%u bytes)", name,
                       type.m_typeSize);
  }
  const std::uint32_t provided = type.getSerializedSizeProvider(&sample)();
  if (first.length > provided) {
    grf::fuzz::finding("%s: serialised to %u bytes, the size provider said at most %u", name, first.length, provided);
  }
  auto back = std::make_unique<T>();
  if (!type.deserialize(&first, back.get())) grf::fuzz::finding("%s: its own serialisation does not read back", name);
  SerializedPayload_t second(type.m_typeSize);
  if (!type.serialize(back.get(), &second)) grf::fuzz::finding("%s: the sample read back does not serialise", name);
  if (first.length != second.length || std::memcmp(first.data, second.data, first.length) != 0) {
    grf::fuzz::finding("%s: serialise, read back, serialise: other bytes (%u, then %u bytes)", name, first.length,
                       second.length);
  }
}

// Deserialises as the DataReader does, computes the key, runs `check` (the validator and what an
// accepted sample goes on to); round-trips an accepted sample.
template <class T, class PubSub, class Check>
void receive(const char* name, const std::uint8_t* data, std::size_t size, Check&& check) {
  static PubSub type;
  SerializedPayload_t payload;
  fill(payload, data, size);
  auto sample = std::make_unique<T>();
  try {
    if (!type.deserialize(&payload, sample.get())) {
      grf::fuzz::note("%s: does not deserialise", name);
      return;
    }
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    grf::fuzz::finding("%s: %s escaped deserialize (DataReader::take would throw it)", name, e.what());
  }
  if (type.m_isGetKeyDefined) {
    InstanceHandle_t handle;
    type.getKey(sample.get(), &handle, false);
  }
  const Reject r = check(*sample);
  grf::fuzz::note("%s: %s", name, grf::dds::rejectName(r));
  if (r != Reject::None) return;
  checkRoundTrip(type, *sample, name);
}

// What grf::dds::WorldFollower does with a grf/world sample.
Reject receiveWorldInfo(const grf_msgs::WorldInfo& w) {
  Reject r = grf::dds::checkWorldInfo(w);
  if (r != Reject::None) return r;
  try {
    const grf::Scenario s = grf::dds::scenarioFromWorldInfo(w);
    if (s.robotCount() != w.robot_count() || s.groupCount() != w.group_count()) return Reject::Invalid;
    // What the agents and the monitor build from it.
    const grf::dds::SwarmShape of = grf::dds::SwarmShape::of(s);
    if (of.group_of.size() != of.robots) grf::fuzz::finding("grf/world: SwarmShape::of() is inconsistent");
  } catch (const grf::ScenarioError& e) {
    grf::fuzz::note("grf/world: %s", e.what());
    return Reject::Invalid;
  }
  const grf::ObstacleSet obstacles = grf::dds::obstaclesFromWorldInfo(w);
  if (obstacles.segments.size() != w.segments().size() || obstacles.circles.size() != w.circles().size()) {
    grf::fuzz::finding("grf/world: obstaclesFromWorldInfo() lost obstacles");
  }
  return Reject::None;
}

Reject receiveSensing(const grf_msgs::Sensing& s) {
  const Reject r = grf::dds::checkSensing(s, shape(), kSelf);
  if (r != Reject::None) return r;
  grf::Neighbourhood nb;
  grf::dds::fromMsg(s, shape().group_of[kSelf], nb);
  if (nb.neighbours.size() != s.neighbours().size()) grf::fuzz::finding("grf/sensing: fromMsg() lost neighbours");
  return r;
}

Reject receiveRobotState(const grf_msgs::RobotState& m) {
  const Reject r = grf::dds::checkRobotState(m, shape());
  if (r == Reject::None) (void)grf::dds::fromMsg(m);
  return r;
}

Reject receiveSwarm(const grf_msgs::SwarmState& m) {
  const Reject r = grf::dds::checkSwarm(m, shape());
  if (r != Reject::None) return r;
  grf::SwarmState state;
  std::vector<bool> stale;
  grf::dds::fromMsg(m, state, &stale);
  if (state.robots.size() != shape().robots || stale.size() != shape().robots) {
    grf::fuzz::finding("grf/swarm: fromMsg() gave %zu robots for a swarm of %u", state.robots.size(), shape().robots);
  }
  return r;
}

Reject receiveMetrics(const grf_msgs::SwarmMetrics& m) {
  const Reject r = grf::dds::checkMetrics(m, shape());
  if (r != Reject::None) return r;
  grf::SwarmMetrics metrics;
  grf::dds::fromMsg(m, metrics);
  return r;
}

Reject receiveStatus(const grf_msgs::AgentStatus& a) {
  const Reject r = grf::dds::checkStatus(a, shape());
  if (r != Reject::None) return r;
  (void)grf::dds::fromMsg(a.state());
  (void)grf::dds::fromMsg(a.source());
  return r;
}

Reject receiveControl(const grf_msgs::OperatorCommand& c) {
  const Reject r = grf::dds::checkOperatorCommand(c, shape());
  if (r != Reject::None) return r;
  const grf::OperatorRequest req = grf::dds::fromMsg(c);
  (void)grf::describe(req);
  (void)grf::operatorAllows(grf::RunMode::LockStep, req.action);
  return r;
}

template <class Msg>
Reject receivePose(const Msg& m) {
  grf::dds::ros2::StampedPose pose;
  return grf::dds::ros2::fromMsg(m, pose);
}

Reject receiveTwist(const gm::Twist_& m) {
  grf::BaseCommand c;
  return grf::dds::ros2::fromMsg(m, c);
}

using Receiver = void (*)(const std::uint8_t*, std::size_t);

struct TopicType {
  const char* name;
  Receiver receive;
};

// Indexed by the input's first byte (modulo kTypes).
const TopicType kTypesTable[] = {
    {"WorldInfo",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::WorldInfo, grf_msgs::WorldInfoPubSubType>("WorldInfo", d, n, receiveWorldInfo);
     }},
    {"Sensing",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::Sensing, grf_msgs::SensingPubSubType>("Sensing", d, n, receiveSensing);
     }},
    {"VelocityCommand",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::VelocityCommand, grf_msgs::VelocityCommandPubSubType>(
           "VelocityCommand", d, n,
           [](const grf_msgs::VelocityCommand& c) { return grf::dds::checkCommand(c, shape()); });
     }},
    {"RobotState",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::RobotState, grf_msgs::RobotStatePubSubType>("RobotState", d, n, receiveRobotState);
     }},
    {"SwarmState",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::SwarmState, grf_msgs::SwarmStatePubSubType>("SwarmState", d, n, receiveSwarm);
     }},
    {"SwarmMetrics",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::SwarmMetrics, grf_msgs::SwarmMetricsPubSubType>("SwarmMetrics", d, n, receiveMetrics);
     }},
    {"AgentStatus",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::AgentStatus, grf_msgs::AgentStatusPubSubType>("AgentStatus", d, n, receiveStatus);
     }},
    {"OperatorCommand",
     [](const std::uint8_t* d, std::size_t n) {
       receive<grf_msgs::OperatorCommand, grf_msgs::OperatorCommandPubSubType>("OperatorCommand", d, n, receiveControl);
     }},
    {"PoseStamped",
     [](const std::uint8_t* d, std::size_t n) {
       receive<gm::PoseStamped_, gm::PoseStamped_PubSubType>("PoseStamped", d, n, receivePose<gm::PoseStamped_>);
     }},
    {"Odometry",
     [](const std::uint8_t* d, std::size_t n) {
       receive<nm::Odometry_, nm::Odometry_PubSubType>("Odometry", d, n, receivePose<nm::Odometry_>);
     }},
    {"Twist", [](const std::uint8_t* d,
                 std::size_t n) { receive<gm::Twist_, gm::Twist_PubSubType>("Twist", d, n, receiveTwist); }},
};
constexpr std::size_t kTypes = sizeof kTypesTable / sizeof kTypesTable[0];

// ---- seeds ---------------------------------------------------------------------------------------

std::size_t indexOf(const char* name) {
  for (std::size_t i = 0; i < kTypes; ++i) {
    if (std::string_view(kTypesTable[i].name) == name) return i;
  }
  std::abort();
}

// One seed file: the type's selector byte, then the sample as its PubSubType serialises it.
template <class PubSub, class T>
void writeSeed(const fs::path& dir, const char* type_name, const std::string& variant, T& sample) {
  PubSub type;
  SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&sample, &payload)) {
    std::fprintf(stderr, "cannot serialise the %s seed %s\n", type_name, variant.c_str());
    std::exit(1);
  }
  std::ofstream out(dir / (std::string(type_name) + "-" + variant), std::ios::binary | std::ios::trunc);
  const char selector = static_cast<char>(indexOf(type_name));
  out.write(&selector, 1);
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

grf_msgs::Neighbour neighbour(std::uint32_t id, std::uint32_t group, double rx, double ry) {
  grf_msgs::Neighbour n;
  n.id(id);
  n.group(group);
  n.rx(rx);
  n.ry(ry);
  n.rvx(-0.01);
  n.rvy(0.02);
  return n;
}

void writeSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  const grf::Scenario sc = grf::parseScenario(kShapeScenario, "fuzz-shape");
  {
    auto w = grf::dds::makeWorldInfo(sc, "fuzz-shape-20240101T000000-1");
    writeSeed<grf_msgs::WorldInfoPubSubType>(dir, "WorldInfo", "start", *w);
    w->paused(true);
    w->paused_step(42);
    w->halted({2, 5});
    writeSeed<grf_msgs::WorldInfoPubSubType>(dir, "WorldInfo", "paused-halted", *w);
    w->ended(true);
    writeSeed<grf_msgs::WorldInfoPubSubType>(dir, "WorldInfo", "ended", *w);
    const grf::Scenario rt =
        grf::parseScenario(kShapeScenario, "fuzz-shape", {"run.mode=realtime", "run.source=peer", "run.transport=udp"});
    auto r = grf::dds::makeWorldInfo(rt, "rt");
    writeSeed<grf_msgs::WorldInfoPubSubType>(dir, "WorldInfo", "realtime-peer", *r);
  }
  {
    grf_msgs::Sensing s;
    s.robot_id(kSelf);
    s.step(7);
    s.vx(0.05);
    s.vy(-0.025);
    writeSeed<grf_msgs::SensingPubSubType>(dir, "Sensing", "alone", s);
    s.neighbours({neighbour(0, 0, 0.1, 0.2), neighbour(2, 1, -0.3, 0.05), neighbour(5, 2, 0.0, -0.4)});
    grf_msgs::Segment seg;
    seg.ax(-1.0);
    seg.ay(0.5);
    seg.bx(1.0);
    seg.by(0.5);
    seg.line(true);
    grf_msgs::Circle c;
    c.cx(0.2);
    c.cy(0.3);
    c.radius(0.1);
    s.segments({seg});
    s.circles({c});
    s.transmission(1);
    s.extra_copies(2);
    writeSeed<grf_msgs::SensingPubSubType>(dir, "Sensing", "neighbours", s);
  }
  {
    grf_msgs::VelocityCommand c;
    c.robot_id(3);
    c.step(7);
    c.vx(0.1);
    c.vy(-0.2);
    c.transmission(1);
    writeSeed<grf_msgs::VelocityCommandPubSubType>(dir, "VelocityCommand", "3", c);
  }
  {
    grf_msgs::RobotState r;
    r.id(4);
    r.group(1);
    r.x(0.5);
    r.y(-0.25);
    r.vx(0.01);
    r.vy(0.02);
    r.step(9);
    r.stamp_ns(1700000000000000000);
    writeSeed<grf_msgs::RobotStatePubSubType>(dir, "RobotState", "4", r);
  }
  {
    grf_msgs::SwarmState s;
    s.step(11);
    s.stamp_ns(1700000000000000000);
    std::vector<grf_msgs::RobotPose> poses(shape().robots);
    for (std::uint32_t i = 0; i < shape().robots; ++i) {
      poses[i].group(shape().group_of[i]);
      poses[i].x(0.1 * i);
      poses[i].y(-0.1 * i);
      poses[i].vx(0.01);
      poses[i].vy(0.0);
      poses[i].stale(i == 3);
    }
    s.robots(poses);
    s.extra_copies(1);
    writeSeed<grf_msgs::SwarmStatePubSubType>(dir, "SwarmState", "6", s);
  }
  {
    grf_msgs::SwarmMetrics m;
    m.step(11);
    m.clusters(4);
    m.cohesion(0.3);
    m.velocity_error(0.01);
    m.collisions(2);
    m.group_clusters({1, 2, 1});
    m.group_cohesion({0.1, 0.2, 0.0});
    m.group_velocity_error({0.01, 0.02, 0.0});
    writeSeed<grf_msgs::SwarmMetricsPubSubType>(dir, "SwarmMetrics", "3-groups", m);
  }
  {
    grf_msgs::AgentStatus a;
    a.id(5);
    a.group(2);
    a.state(grf_msgs::Running);
    a.last_step(12);
    a.sampler_mean_us(35.5);
    a.sampler_max_us(120.0);
    a.samples_received(12);
    a.samples_rejected(1);
    a.rejected_nan(1);
    a.commands_published(12);
    a.source(grf_msgs::SourcePeer);
    writeSeed<grf_msgs::AgentStatusPubSubType>(dir, "AgentStatus", "5", a);
  }
  {
    grf_msgs::OperatorCommand c;
    c.request(3);
    c.action(grf_msgs::ActionHalt);
    c.robot_id(2);
    c.run_id("fuzz-shape-20240101T000000-1");
    c.issuer("monitor@host");
    writeSeed<grf_msgs::OperatorCommandPubSubType>(dir, "OperatorCommand", "halt", c);
    c.action(grf_msgs::ActionPause);
    writeSeed<grf_msgs::OperatorCommandPubSubType>(dir, "OperatorCommand", "pause", c);
  }
  {
    grf::dds::ros2::StampedPose p;
    p.pose.position = {0.3, -0.2};
    p.pose.heading = 0.7;
    p.stamp_ns = 1700000000123456789;
    gm::PoseStamped_ ps;
    grf::dds::ros2::toMsg(p, "map", ps);
    writeSeed<gm::PoseStamped_PubSubType>(dir, "PoseStamped", "1", ps);
    nm::Odometry_ odom;
    grf::dds::ros2::toMsg(p, grf::BaseCommand{0.05, 0.0, 0.3}, "odom", "base_link", odom);
    writeSeed<nm::Odometry_PubSubType>(dir, "Odometry", "1", odom);
    gm::Twist_ t;
    grf::dds::ros2::toMsg(grf::BaseCommand{0.05, 0.0, -0.3}, t);
    writeSeed<gm::Twist_PubSubType>(dir, "Twist", "1", t);
  }
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const std::string_view flag = "-grf_write_seeds=";
  for (int i = 1; i < *argc; ++i) {
    const std::string_view arg = (*argv)[i];
    if (arg.substr(0, flag.size()) == flag) {
      writeSeeds(fs::path(std::string(arg.substr(flag.size()))));
      std::exit(0);
    }
  }
  (void)shape();
  return 0;
}

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  kTypesTable[data[0] % kTypes].receive(data + 1, size - 1);
  return 0;
}
