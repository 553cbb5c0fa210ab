// Unit tests of the DDS layer (common/dds): conversions between IDL and core types (bit exact,
// through real serialization), validation of received samples, the content filter class, the
// QoS table and the participant profiles.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "GrfTypesPubSubTypes.h"
#include "grf/dds/content_filter.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/pso_controller.hpp"
#include "grf/scenario.hpp"
#include "grf/sensing.hpp"
#include "grf/world.hpp"

namespace grf::dds {
namespace {

namespace msg = grf_msgs;
using eprosima::fastrtps::rtps::SerializedPayload_t;

std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}
#define EXPECT_BITS(a, b) EXPECT_EQ(bits(a), bits(b)) << (a) << " vs " << (b)

// Serializes with the generated type support and reads back: what crosses the wire.
template <class PubSub>
void wire(const typename PubSub::type& in, typename PubSub::type& out) {
  PubSub ps;
  auto& sample = const_cast<typename PubSub::type&>(in);
  SerializedPayload_t payload(ps.getSerializedSizeProvider(&sample)());
  ASSERT_TRUE(ps.serialize(&sample, &payload));
  ASSERT_TRUE(ps.deserialize(&payload, &out));
}

template <class PubSub>
SerializedPayload_t serialized(const typename PubSub::type& in) {
  PubSub ps;
  auto& sample = const_cast<typename PubSub::type&>(in);
  SerializedPayload_t payload(ps.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(ps.serialize(&sample, &payload));
  return payload;
}

Neighbourhood awkwardNeighbourhood() {
  Neighbourhood nb;
  nb.self_id = 3;
  nb.self_group = 1;
  nb.step = 123456789012ULL;
  nb.own_velocity = {-0.0, std::numeric_limits<double>::denorm_min()};
  for (std::uint32_t k = 0; k < 5; ++k) {
    const double f = 0.1 * k + 1.0 / 3.0;
    nb.neighbours.push_back({4 + 2 * k, k % 2, {f, -f * 1e-300}, {std::nextafter(f, 2.0), -0.0}});
  }
  nb.obstacles.segments.push_back({{1.0 / 7, -2.5}, {3.0, 1e-310}, true});
  nb.obstacles.segments.push_back({{0.1, 0.2}, {0.3, 0.4}, false});
  nb.obstacles.circles.push_back({{-0.7, 0.25}, 0.125});
  return nb;
}

void expectSame(const Neighbourhood& a, const Neighbourhood& b) {
  EXPECT_EQ(a.self_id, b.self_id);
  EXPECT_EQ(a.self_group, b.self_group);
  EXPECT_EQ(a.step, b.step);
  EXPECT_BITS(a.own_velocity.x, b.own_velocity.x);
  EXPECT_BITS(a.own_velocity.y, b.own_velocity.y);
  EXPECT_BITS(a.own_position.x, b.own_position.x);
  EXPECT_BITS(a.own_position.y, b.own_position.y);
  ASSERT_EQ(a.neighbours.size(), b.neighbours.size());
  for (std::size_t k = 0; k < a.neighbours.size(); ++k) {
    EXPECT_EQ(a.neighbours[k].id, b.neighbours[k].id);
    EXPECT_EQ(a.neighbours[k].group, b.neighbours[k].group);
    EXPECT_BITS(a.neighbours[k].rel_position.x, b.neighbours[k].rel_position.x);
    EXPECT_BITS(a.neighbours[k].rel_position.y, b.neighbours[k].rel_position.y);
    EXPECT_BITS(a.neighbours[k].rel_velocity.x, b.neighbours[k].rel_velocity.x);
    EXPECT_BITS(a.neighbours[k].rel_velocity.y, b.neighbours[k].rel_velocity.y);
    const auto ma = a.messageOf(a.neighbours[k]), mb = b.messageOf(b.neighbours[k]);
    ASSERT_EQ(ma.size(), mb.size());
    for (std::size_t m = 0; m < ma.size(); ++m) EXPECT_BITS(ma[m], mb[m]);
  }
  ASSERT_EQ(a.obstacles.segments.size(), b.obstacles.segments.size());
  for (std::size_t k = 0; k < a.obstacles.segments.size(); ++k) {
    EXPECT_BITS(a.obstacles.segments[k].a.x, b.obstacles.segments[k].a.x);
    EXPECT_BITS(a.obstacles.segments[k].a.y, b.obstacles.segments[k].a.y);
    EXPECT_BITS(a.obstacles.segments[k].b.x, b.obstacles.segments[k].b.x);
    EXPECT_BITS(a.obstacles.segments[k].b.y, b.obstacles.segments[k].b.y);
    EXPECT_EQ(a.obstacles.segments[k].line, b.obstacles.segments[k].line);
  }
  ASSERT_EQ(a.obstacles.circles.size(), b.obstacles.circles.size());
  for (std::size_t k = 0; k < a.obstacles.circles.size(); ++k) {
    EXPECT_BITS(a.obstacles.circles[k].centre.x, b.obstacles.circles[k].centre.x);
    EXPECT_BITS(a.obstacles.circles[k].centre.y, b.obstacles.circles[k].centre.y);
    EXPECT_BITS(a.obstacles.circles[k].radius, b.obstacles.circles[k].radius);
  }
}

// ---- conversions ------------------------------------------------------------------------------

TEST(DdsConvert, NeighbourhoodSurvivesTheWireBitForBit) {
  const Neighbourhood in = awkwardNeighbourhood();
  msg::Sensing s, received;
  toMsg(in, s);
  wire<msg::SensingPubSubType>(s, received);
  Neighbourhood out;
  out.neighbours.resize(9);  // stale content must be replaced, not appended to
  fromMsg(received, in.self_group, out);
  expectSame(in, out);
}

TEST(DdsConvert, EmulatedSensingOfAScenarioSurvivesTheWire) {
  Scenario sc = parseScenario("groups: {count: 3, size: 6}\narena: {half_width: 1.0}\nnoise: {level: 0.06}\n", "<t>");
  SwarmState st = initialState(sc);
  SensingModel sm(sc.model, sc.noise, sc.worldObstacles(), sc.seed);
  sm.update(st);
  const auto groups = sc.groupOfRobots();
  for (std::uint32_t i = 0; i < sc.robotCount(); ++i) {
    Neighbourhood nb, back;
    sm.sense(i, nb);
    msg::Sensing s, r;
    toMsg(nb, s);
    wire<msg::SensingPubSubType>(s, r);
    EXPECT_EQ(checkSensing(r, SwarmShape::of(sc), i), Reject::None);
    fromMsg(r, groups[i], back);
    expectSame(nb, back);
  }
}

TEST(DdsConvert, SensingOverItsBoundIsRefusedNotTruncated) {
  Neighbourhood nb = awkwardNeighbourhood();
  nb.neighbours.assign(msg::MAX_NEIGHBOURS + 1, Neighbour{});
  msg::Sensing s;
  EXPECT_THROW(toMsg(nb, s), DdsError);
  Neighbourhood long_message = awkwardNeighbourhood();
  long_message.messages.assign(msg::MAX_CONTROLLER_MESSAGE + 1, 0.5);
  long_message.neighbours[0].message_size = msg::MAX_CONTROLLER_MESSAGE + 1;
  EXPECT_THROW(toMsg(long_message, s), DdsError);
}

// pso-orca's inputs: the robot's own position and its neighbours' messages (the last one empty:
// that neighbour has sent nothing yet), as the world's sensing emulation gives them.
TEST(DdsConvert, OwnPositionAndMessagesSurviveTheWire) {
  Scenario sc = parseScenario(
      "controller: pso-orca\ngroups: {count: 2, size: 3}\narena: {half_width: 1.0}\nmodel: {sensing_range: 1.5}\n",
      "<t>");
  SwarmState st = initialState(sc);
  std::vector<std::vector<double>> messages(sc.robotCount());
  for (std::uint32_t i = 0; i + 1 < sc.robotCount(); ++i) {
    for (std::size_t k = 0; k < psoMessageSize(sc.groupCount()); ++k) messages[i].push_back(1.0 / (3.0 + i + k));
  }
  SensingModel sm(sc.model, sc.noise, sc.worldObstacles(), sc.seed);
  sm.setMessages(&messages);
  sm.update(st);
  for (std::uint32_t i = 0; i < sc.robotCount(); ++i) {
    Neighbourhood nb, back;
    sm.sense(i, nb);
    EXPECT_EQ(nb.own_position, st.robots[i].position);
    ASSERT_FALSE(nb.neighbours.empty());
    for (const Neighbour& n : nb.neighbours) EXPECT_EQ(n.message_size, messages[n.id].size());
    msg::Sensing s, r;
    toMsg(nb, s);
    wire<msg::SensingPubSubType>(s, r);
    EXPECT_EQ(checkSensing(r, SwarmShape::of(sc), i), Reject::None);
    fromMsg(r, sc.groupOfRobots()[i], back);
    expectSame(nb, back);
  }
}

TEST(DdsConvert, SwarmStateAndRobotStates) {
  SwarmState st;
  st.step = 77;
  st.robots.push_back({0, 0, {-0.0, 1e-310}, {0.25, -1.0 / 3}});
  st.robots.push_back({1, 1, {4.5, -4.5}, {std::numeric_limits<double>::max(), 0.0}});
  std::vector<msg::RobotState> samples;
  toMsgs(st, 42, samples);
  ASSERT_EQ(samples.size(), 2u);
  std::vector<msg::RobotState> received(2);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(samples[i].step(), 77u);
    EXPECT_EQ(samples[i].stamp_ns(), 42);
    wire<msg::RobotStatePubSubType>(samples[i], received[i]);
  }
  SwarmState back;
  fromMsgs(received, 77, back);
  ASSERT_EQ(back.robots.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.robots[i].id, st.robots[i].id);
    EXPECT_EQ(back.robots[i].group, st.robots[i].group);
    EXPECT_BITS(back.robots[i].position.x, st.robots[i].position.x);
    EXPECT_BITS(back.robots[i].position.y, st.robots[i].position.y);
    EXPECT_BITS(back.robots[i].velocity.x, st.robots[i].velocity.x);
    EXPECT_BITS(back.robots[i].velocity.y, st.robots[i].velocity.y);
  }
}

// The agent states: their names in the logs, and which of them count as in the run.
TEST(DdsConvert, AgentStateNames) {
  // The IDL's states map one to one onto the core's, whose names every log line uses.
  for (const msg::AgentState s : {msg::Starting, msg::Running, msg::Stale, msg::Stopping}) {
    EXPECT_EQ(toMsg(fromMsg(s)), s);
  }
  EXPECT_STREQ(agentStateName(fromMsg(msg::Starting)), "starting");
  EXPECT_STREQ(agentStateName(fromMsg(msg::Running)), "running");
  EXPECT_STREQ(agentStateName(fromMsg(msg::Stale)), "stale");
  EXPECT_STREQ(agentStateName(fromMsg(msg::Stopping)), "stopping");
  EXPECT_FALSE(agentIsUp(fromMsg(msg::Starting)));
  EXPECT_TRUE(agentIsUp(fromMsg(msg::Running)));
  EXPECT_TRUE(agentIsUp(fromMsg(msg::Stale)));
  EXPECT_FALSE(agentIsUp(fromMsg(msg::Stopping)));
}

TEST(DdsConvert, SwarmMetrics) {
  SwarmMetrics m;
  m.step = 9;
  m.clusters = 4;
  m.cohesion = 1.0 / 3;
  m.velocity_error = -0.0;
  m.collisions = 2;
  m.group_clusters = {1, 3};
  m.group_cohesion = {0.5, 0.25};
  m.group_velocity_error = {1e-300, 2.0};
  msg::SwarmMetrics s, r;
  toMsg(m, s);
  wire<msg::SwarmMetricsPubSubType>(s, r);
  SwarmMetrics back;
  fromMsg(r, back);
  EXPECT_EQ(back.step, 9u);
  EXPECT_EQ(back.clusters, 4);
  EXPECT_BITS(back.cohesion, m.cohesion);
  EXPECT_BITS(back.velocity_error, m.velocity_error);
  EXPECT_EQ(back.collisions, 2);
  EXPECT_EQ(back.group_clusters, m.group_clusters);
  EXPECT_EQ(back.group_cohesion, m.group_cohesion);
  EXPECT_EQ(back.group_velocity_error, m.group_velocity_error);
}

TEST(DdsConvert, WorldInfoCarriesTheWholeScenario) {
  const Scenario sc = parseScenario(
      "name: wi-test\nseed: 99\nsteps: 1234\ngroups: {sizes: [2, 3, 1]}\n"
      "arena:\n  half_width: 2.5\n  obstacles:\n    - circle: {x: 0.5, y: -0.5, radius: 0.25}\n"
      "    - polygon: [[0, 0], [1, 0], [1, 1]]\n"
      "noise: {level: 0.02, mode: per_robot}\nrun: {mode: realtime, rate_hz: 12.5, domain: 17}\n",
      "<t>");
  auto info = makeWorldInfo(sc, "run-1");
  auto received = std::make_unique<msg::WorldInfo>();
  wire<msg::WorldInfoPubSubType>(*info, *received);
  EXPECT_EQ(checkWorldInfo(*received), Reject::None);
  EXPECT_EQ(received->run_id().to_string(), "run-1");
  EXPECT_EQ(received->seed(), 99u);
  EXPECT_EQ(received->mode(), msg::RealTime);
  EXPECT_EQ(received->robot_count(), 6u);
  EXPECT_EQ(received->group_count(), 3u);
  const Scenario back = scenarioFromWorldInfo(*received);
  Scenario expected = sc;
  expected.source.clear();
  Scenario got = back;
  got.source.clear();
  EXPECT_EQ(scenarioToYaml(got), scenarioToYaml(expected));
  const ObstacleSet w = sc.worldObstacles(), o = obstaclesFromWorldInfo(*received);
  ASSERT_EQ(o.segments.size(), w.segments.size());
  for (std::size_t k = 0; k < w.segments.size(); ++k) {
    EXPECT_BITS(o.segments[k].a.x, w.segments[k].a.x);
    EXPECT_BITS(o.segments[k].b.y, w.segments[k].b.y);
    EXPECT_EQ(o.segments[k].line, w.segments[k].line);
  }
  EXPECT_TRUE(o.segments[0].line);  // the walls are lines
  ASSERT_EQ(o.circles.size(), 1u);
  EXPECT_BITS(o.circles[0].radius, 0.25);
  // --set on top of the received scenario.
  EXPECT_EQ(scenarioFromWorldInfo(*received, {"run.domain=3"}).run.domain, 3u);
}

// ---- validation ------------------------------------------------------------------------------

class DdsValidate : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario = parseScenario("groups: {sizes: [3, 3]}", "<t>");  // ids 0-2 group 0, 3-5 group 1
    shape = SwarmShape::of(scenario);
    good.robot_id(1);
    good.step(5);
    good.vx(0.1);
    good.vy(-0.2);
    for (std::uint32_t id : {0u, 2u, 4u}) {
      msg::Neighbour n;
      n.id(id);
      n.group(id < 3 ? 0 : 1);
      n.rx(0.1);
      n.ry(0.2);
      good.neighbours().push_back(n);
    }
    msg::Segment seg;
    seg.line(true);
    good.segments().push_back(seg);
  }
  Scenario scenario;
  SwarmShape shape;
  msg::Sensing good;
};

TEST_F(DdsValidate, GoodSensingPasses) { EXPECT_EQ(checkSensing(good, shape, 1), Reject::None); }

// The copies of an answer a lock-step world may ask for (CopyPolicy): more is a bad sample.
TEST_F(DdsValidate, ExtraCopiesBounded) {
  auto s = good;
  s.extra_copies(msg::MAX_EXTRA_COPIES);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::None);
  s.extra_copies(msg::MAX_EXTRA_COPIES + 1);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Invalid);
  msg::SwarmState swarm;
  toMsg(initialState(scenario), 0, nullptr, swarm);
  EXPECT_EQ(checkSwarm(swarm, shape), Reject::None);
  swarm.extra_copies(msg::MAX_EXTRA_COPIES + 1);
  EXPECT_EQ(checkSwarm(swarm, shape), Reject::Invalid);
}

TEST_F(DdsValidate, SensingNonFinite) {
  auto s = good;
  s.neighbours()[1].rx(std::nan(""));
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::NonFinite);
  s = good;
  s.vy(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::NonFinite);
  s = good;
  s.segments()[0].bx(std::nan(""));
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::NonFinite);
  s = good;
  msg::Circle c;
  c.radius(-1.0);
  s.circles().push_back(c);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Invalid);
}

TEST_F(DdsValidate, SensingIdsAndGroups) {
  auto s = good;
  EXPECT_EQ(checkSensing(s, shape, 2), Reject::UnknownId) << "a sample for another robot";
  s.robot_id(6);
  EXPECT_EQ(checkSensing(s, shape, 6), Reject::UnknownId) << "robot id >= robot count";
  s = good;
  s.neighbours()[2].id(6);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::UnknownId);
  s = good;
  s.neighbours()[2].group(2);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::UnknownGroup) << "group >= group count";
  s = good;
  s.neighbours()[0].group(1);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::UnknownGroup) << "not the group of that id";
}

TEST_F(DdsValidate, SensingDuplicatesOrderAndSelf) {
  auto s = good;
  s.neighbours()[1] = s.neighbours()[0];
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Duplicate);
  s = good;
  std::swap(s.neighbours()[0], s.neighbours()[2]);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Duplicate) << "unsorted";
  s = good;
  s.neighbours()[1].id(1);
  s.neighbours()[1].group(0);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Duplicate) << "itself";
}

TEST_F(DdsValidate, SensingOversize) {
  auto s = good;
  s.neighbours().resize(msg::MAX_NEIGHBOURS + 1);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Oversize);
  s = good;
  s.segments().resize(msg::MAX_SENSED_SEGMENTS + 1);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Oversize);
  s = good;
  s.circles().resize(msg::MAX_SENSED_CIRCLES + 1);
  EXPECT_EQ(checkSensing(s, shape, 1), Reject::Oversize);
  // An oversize sequence crosses this fastcdr without complaint: the check above is what stops it.
  s = good;
  s.neighbours().resize(msg::MAX_NEIGHBOURS + 5);
  msg::Sensing r;
  wire<msg::SensingPubSubType>(s, r);
  EXPECT_EQ(r.neighbours().size(), msg::MAX_NEIGHBOURS + 5);
  EXPECT_EQ(checkSensing(r, shape, 1), Reject::Oversize);
}

// Controller messages (pso-orca's gossip): of the controller's size or empty, finite, within
// their bound; any other is a bad sample, dropped and counted.
TEST_F(DdsValidate, ControllerMessages) {
  const Scenario pso = parseScenario("controller: pso-orca\ngroups: {sizes: [3, 3]}", "<t>");
  const SwarmShape pso_shape = SwarmShape::of(pso);
  ASSERT_EQ(pso_shape.message_size, 7u);  // n, then (count, x, y) for 2 groups
  EXPECT_EQ(shape.message_size, 0u) << "the GRF sends none";
  auto s = good;
  s.x(0.5);
  s.y(-1.5);
  const auto withMessage = [&](std::uint32_t size, std::size_t doubles) {
    auto m = s;
    m.neighbours()[0].message_size(size);
    m.messages().assign(doubles, 0.25);
    return m;
  };
  EXPECT_EQ(checkSensing(withMessage(7, 7), pso_shape, 1), Reject::None);
  EXPECT_EQ(checkSensing(withMessage(7, 7), shape, 1), Reject::Invalid) << "a message where the controller sends none";
  EXPECT_EQ(checkSensing(withMessage(6, 6), pso_shape, 1), Reject::Invalid) << "a message of the wrong length";
  EXPECT_EQ(checkSensing(withMessage(msg::MAX_CONTROLLER_MESSAGE + 1, msg::MAX_CONTROLLER_MESSAGE + 1), pso_shape, 1),
            Reject::Oversize);
  EXPECT_EQ(checkSensing(withMessage(7, 8), pso_shape, 1), Reject::Invalid) << "messages longer than their sizes";
  EXPECT_EQ(checkSensing(withMessage(7, 6), pso_shape, 1), Reject::Invalid) << "messages shorter than their sizes";
  EXPECT_EQ(checkSensing(withMessage(0, 7), pso_shape, 1), Reject::Invalid) << "messages no neighbour sent";
  auto bad = withMessage(7, 7);
  bad.messages()[3] = std::nan("");
  EXPECT_EQ(checkSensing(bad, pso_shape, 1), Reject::NonFinite);
  auto oversize = withMessage(7, 7);
  oversize.messages().assign(msg::MAX_SENSED_MESSAGES + 1, 0.25);
  EXPECT_EQ(checkSensing(oversize, pso_shape, 1), Reject::Oversize);
  s = good;
  s.x(std::numeric_limits<double>::infinity());
  EXPECT_EQ(checkSensing(s, pso_shape, 1), Reject::NonFinite) << "own position";

  msg::VelocityCommand c;
  c.robot_id(5);
  EXPECT_EQ(checkCommand(c, pso_shape), Reject::None) << "no message yet";
  c.message().assign(7, 1.0);
  EXPECT_EQ(checkCommand(c, pso_shape), Reject::None);
  c.message().assign(8, 1.0);
  EXPECT_EQ(checkCommand(c, pso_shape), Reject::Invalid);
  c.message().assign(msg::MAX_CONTROLLER_MESSAGE + 1, 1.0);
  EXPECT_EQ(checkCommand(c, pso_shape), Reject::Oversize);
  c.message().assign(7, 1.0);
  c.message()[0] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkCommand(c, pso_shape), Reject::NonFinite);
  InputGuard guard("grf/cmd");
  EXPECT_FALSE(guard.accept(checkCommand(c, pso_shape)));
  EXPECT_EQ(guard.counters().rejected, 1u);
  EXPECT_EQ(guard.counters().non_finite, 1u);
}

TEST_F(DdsValidate, OtherTopics) {
  msg::VelocityCommand c;
  c.robot_id(5);
  c.vx(0.5);
  EXPECT_EQ(checkCommand(c, shape), Reject::None);
  c.vy(std::nan(""));
  EXPECT_EQ(checkCommand(c, shape), Reject::NonFinite);
  c.robot_id(6);
  EXPECT_EQ(checkCommand(c, shape), Reject::UnknownId);

  msg::RobotState r;
  r.id(4);
  r.group(1);
  EXPECT_EQ(checkRobotState(r, shape), Reject::None);
  r.group(0);
  EXPECT_EQ(checkRobotState(r, shape), Reject::UnknownGroup);
  r.group(1);
  r.x(std::numeric_limits<double>::infinity());
  EXPECT_EQ(checkRobotState(r, shape), Reject::NonFinite);

  msg::SwarmMetrics m;
  m.group_clusters({1, 1});
  m.group_cohesion({0.1, 0.2});
  m.group_velocity_error({0.1, 0.2});
  EXPECT_EQ(checkMetrics(m, shape), Reject::None);
  m.group_cohesion()[1] = std::nan("");
  EXPECT_EQ(checkMetrics(m, shape), Reject::NonFinite);
  m.group_clusters().push_back(1);
  EXPECT_EQ(checkMetrics(m, shape), Reject::UnknownGroup);
  m.group_clusters().resize(msg::MAX_GROUPS + 1);
  EXPECT_EQ(checkMetrics(m, shape), Reject::Oversize);

  msg::AgentStatus a;
  a.id(0);
  a.group(0);
  EXPECT_EQ(checkStatus(a, shape), Reject::None);
  a.group(1);
  EXPECT_EQ(checkStatus(a, shape), Reject::UnknownGroup);
  a.group(0);
  a.source(msg::SourcePeer);
  EXPECT_EQ(checkStatus(a, shape), Reject::None);
  a.source(static_cast<msg::NeighbourSource>(2));  // outside the enum: from a foreign or broken writer
  EXPECT_EQ(checkStatus(a, shape), Reject::Invalid);
  EXPECT_EQ(fromMsg(toMsg(NeighbourSource::Peer)), NeighbourSource::Peer);
  EXPECT_EQ(fromMsg(toMsg(NeighbourSource::Sensing)), NeighbourSource::Sensing);

  auto w = makeWorldInfo(scenario, "r");
  EXPECT_EQ(checkWorldInfo(*w), Reject::None);
  w->segments().resize(msg::MAX_ARENA_SEGMENTS + 1);
  EXPECT_EQ(checkWorldInfo(*w), Reject::Oversize);
}

TEST(DdsGuard, CountsByCategory) {
  InputGuard guard("test/topic", std::chrono::milliseconds(0));
  EXPECT_TRUE(guard.accept(Reject::None));
  EXPECT_FALSE(guard.accept(Reject::NonFinite, "x"));
  EXPECT_FALSE(guard.check(Reject::Duplicate, [] { return std::string("robot 3"); }));
  EXPECT_FALSE(guard.accept(Reject::Oversize));
  EXPECT_FALSE(guard.accept(Reject::UnknownGroup));
  EXPECT_FALSE(guard.accept(Reject::UnknownId));
  EXPECT_FALSE(guard.accept(Reject::StaleStep));
  const RejectCounters& c = guard.counters();
  EXPECT_EQ(c.received, 7u);
  EXPECT_EQ(c.rejected, 6u);
  EXPECT_EQ(c.non_finite, 1u);
  EXPECT_EQ(c.duplicate, 1u);
  EXPECT_EQ(c.oversize, 1u);
  EXPECT_EQ(c.unknown_group, 1u);
  EXPECT_EQ(c.unknown_id, 1u);
  EXPECT_EQ(c.stale_step, 1u);
  EXPECT_NE(c.summary().find("oversize 1"), std::string::npos);
}

// ---- the content filter class -----------------------------------------------------------------

struct Params {
  std::vector<const char*> values;
  eprosima::fastdds::dds::LoanableSequence<const char*> seq;
  explicit Params(std::vector<const char*> v) : values(std::move(v)) {
    seq.length(static_cast<eprosima::fastdds::dds::LoanableCollection::size_type>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
      seq[static_cast<eprosima::fastdds::dds::LoanableCollection::size_type>(i)] = values[i];
  }
};

eprosima::fastdds::dds::IContentFilter* makeFilter(const char* type, const char* expr, std::vector<const char*> p) {
  Params params(std::move(p));
  eprosima::fastdds::dds::IContentFilter* f = nullptr;
  auto rc = GrfContentFilterFactory::instance().create_content_filter(kFilterClass, type, nullptr, expr, params.seq, f);
  return rc == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ? f : nullptr;
}

TEST(DdsContentFilter, KeyEqualityOnSerializedSamples) {
  auto* f = makeFilter("grf_msgs::Sensing", "robot_id = %0", {"7"});
  ASSERT_NE(f, nullptr);
  eprosima::fastdds::dds::IContentFilter::FilterSampleInfo info;
  msg::Sensing s = [] {
    msg::Sensing x;
    x.neighbours().resize(3);
    return x;
  }();
  for (std::uint32_t id : {0u, 7u, 8u, 0x07000000u, 0xFFFFFFFFu}) {
    s.robot_id(id);
    EXPECT_EQ(f->evaluate(serialized<msg::SensingPubSubType>(s), info, {}), id == 7) << id;
  }
  // Parameters updated in place (set_expression_parameters): expression kept.
  Params p2({"8"});
  ASSERT_EQ(GrfContentFilterFactory::instance().create_content_filter(kFilterClass, "grf_msgs::Sensing", nullptr,
                                                                      nullptr, p2.seq, f),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  s.robot_id(8);
  EXPECT_TRUE(f->evaluate(serialized<msg::SensingPubSubType>(s), info, {}));
  GrfContentFilterFactory::instance().delete_content_filter(kFilterClass, f);

  auto* g = makeFilter("grf_msgs::RobotState", "id=%0", {"3"});
  ASSERT_NE(g, nullptr);
  msg::RobotState r;
  r.id(3);
  EXPECT_TRUE(g->evaluate(serialized<msg::RobotStatePubSubType>(r), info, {}));
  r.id(4);
  EXPECT_FALSE(g->evaluate(serialized<msg::RobotStatePubSubType>(r), info, {}));
  GrfContentFilterFactory::instance().delete_content_filter(kFilterClass, g);
}

TEST(DdsContentFilter, BoxOnRobotStatePositions) {
  auto* f =
      makeFilter("grf_msgs::RobotState", "x > %0 AND x < %1 AND y > %2 AND y < %3", {"-0.75", "0.25", "-1e-1", "1.5"});
  ASSERT_NE(f, nullptr);
  eprosima::fastdds::dds::IContentFilter::FilterSampleInfo info;
  msg::RobotState r;
  r.id(1);
  r.group(2);
  r.vx(99);
  r.vy(-99);
  const struct {
    double x, y;
    bool in;
  } cases[] = {{0, 0, true},     {-0.75, 0, false},   {0.2499, 1.4999, true}, {0.26, 0, false},
               {0, -0.2, false}, {-0.7, -0.09, true}, {0, 1.5, false}};
  for (const auto& c : cases) {
    r.x(c.x);
    r.y(c.y);
    EXPECT_EQ(f->evaluate(serialized<msg::RobotStatePubSubType>(r), info, {}), c.in) << c.x << ", " << c.y;
  }
  GrfContentFilterFactory::instance().delete_content_filter(kFilterClass, f);
}

TEST(DdsContentFilter, RefusesWhatItDoesNotUnderstand) {
  EXPECT_EQ(makeFilter("grf_msgs::Sensing", "step = %0", {"1"}), nullptr);
  EXPECT_EQ(makeFilter("grf_msgs::Sensing", "robot_id = %0", {"-1"}), nullptr);
  EXPECT_EQ(makeFilter("grf_msgs::Sensing", "robot_id = %0", {"x"}), nullptr);
  EXPECT_EQ(makeFilter("grf_msgs::Sensing", "x > %0 AND x < %1 AND y > %2 AND y < %3", {"0", "1", "0", "1"}), nullptr);
  EXPECT_EQ(makeFilter("grf_msgs::RobotState", "x > %0 AND x < %1 AND y > %2 AND y < %3", {"0", "1", "0"}), nullptr);
  EXPECT_EQ(makeFilter("grf_msgs::RobotState", "x > %0 OR x < %1 AND y > %2 AND y < %3", {"0", "1", "0", "1"}),
            nullptr);
}

// ---- QoS and profiles ------------------------------------------------------------------------

TEST(DdsQos, SizedForTheSwarm) {
  QosSettings s;
  s.robots = 150;
  for (TopicKind t : {TopicKind::Sensing, TopicKind::Cmd, TopicKind::Pose, TopicKind::State, TopicKind::Status}) {
    const auto r = readerQos(t, s);
    const auto w = writerQos(t, s);
    EXPECT_GE(r.resource_limits().max_instances, 150);
    EXPECT_GE(r.resource_limits().max_samples, 150);
    EXPECT_GE(w.resource_limits().max_instances, 150);
    EXPECT_GE(w.writer_resource_limits().reader_filters_allocation.maximum, 150u);
    EXPECT_EQ(r.history().depth, 1);
    EXPECT_EQ(r.data_sharing().kind(), eprosima::fastdds::dds::OFF);
  }
  EXPECT_EQ(readerQos(TopicKind::World, s).durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(readerQos(TopicKind::World, s).reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  s.status_lease_s = 2.5;
  EXPECT_EQ(writerQos(TopicKind::Status, s).liveliness().lease_duration, eprosima::fastrtps::Duration_t(2.5));
  EXPECT_EQ(readerQos(TopicKind::State, s).reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS);
  s.state_reliable = true;
  EXPECT_EQ(writerQos(TopicKind::State, s).reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writerQos(TopicKind::Cmd, s).deadline().period, eprosima::fastrtps::c_TimeInfinite);
  s.realtime = true;
  s.command_deadline_s = 0.25;
  EXPECT_EQ(readerQos(TopicKind::Cmd, s).deadline().period, eprosima::fastrtps::Duration_t(0.25));
}

TEST(DdsProfiles, EveryTransportHasAProfile) {
  for (const char* t : {"shm", "udp", "discovery", "secure"}) EXPECT_NO_THROW(profileFile(t)) << t;
  EXPECT_THROW(profileFile("carrier-pigeon"), DdsError);
}

TEST(DdsProfiles, MissingDirectoryIsAClearError) {
  const char* old = std::getenv("GRF_FASTDDS_PROFILES");
  const std::string saved = old ? old : "";
  setenv("GRF_FASTDDS_PROFILES", "/nonexistent/grf-profiles", 1);
  try {
    profileDirectory();
    ADD_FAILURE() << "no error";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/grf-profiles"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("GRF_FASTDDS_PROFILES"), std::string::npos);
  }
  if (old) {
    setenv("GRF_FASTDDS_PROFILES", saved.c_str(), 1);
  } else {
    unsetenv("GRF_FASTDDS_PROFILES");
  }
}

TEST(DdsProfiles, DiscoveryServerFromTheEnvironment) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_FALSE(applyDiscoveryServerEnv(qos, nullptr));
  EXPECT_FALSE(applyDiscoveryServerEnv(qos, ""));
  ASSERT_TRUE(applyDiscoveryServerEnv(qos, "127.0.0.1:11811;;10.1.2.3:4000"));
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(d.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol::CLIENT);
  EXPECT_EQ(d.m_DiscoveryServers.size(), 2u);
  EXPECT_THROW(applyDiscoveryServerEnv(qos, "not a locator"), DdsError);
}

// A real participant from the default profile, with a filtered reader and a writer.
TEST(DdsParticipant, ShmProfileAndFilteredTopic) {
  Participant p({"shm", 230, "grf-dds-unit-test"});
  QosSettings qs;
  qs.robots = 4;
  Notifier n;
  auto* cft =
      p.filteredTopic(p.topic<msg::SensingPubSubType>(topics::kSensing), "grf/sensing/robot2", "robot_id = %0", {"2"});
  Reader<msg::SensingPubSubType> reader(p, cft, readerQos(TopicKind::Sensing, qs), &n);
  Writer<msg::SensingPubSubType> writer(p, topics::kSensing, writerQos(TopicKind::Sensing, qs), &n);
  for (int i = 0; i < 100 && (writer.matched() < 1 || reader.matched() < 1); ++i)
    n.wait(n.generation(), std::chrono::milliseconds(20));
  ASSERT_GE(writer.matched(), 1);
  msg::Sensing s;
  for (std::uint32_t id = 0; id < 4; ++id) {
    s.robot_id(id);
    s.step(10 + id);
    ASSERT_TRUE(writer.write(s));
  }
  msg::Sensing got;
  eprosima::fastdds::dds::SampleInfo info;
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 50 && ids.empty(); ++i) {
    while (reader.take(got, info)) {
      if (info.valid_data) ids.push_back(got.robot_id());
    }
    if (ids.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(ids, std::vector<std::uint32_t>{2});
  EXPECT_THROW(p.filteredTopic(p.topic<msg::SensingPubSubType>(topics::kSensing), "bad", "step > %0", {"1"}), DdsError);
}

// Each endpoint's listener keeps the participants of its matched remotes (the world asks it
// whether an agent heard on grf/status also reads grf/world): two participants, a writer on
// one and a reader on the other, each sees the other's participant, and not once it is gone.
TEST(DdsParticipant, MatchedParticipantsFollowTheMatches) {
  Participant a({"shm", 232, "grf-dds-unit-test-a"});
  Participant b({"shm", 232, "grf-dds-unit-test-b"});
  const auto prefixOf = [](const Participant& p) { return p.get()->guid().guidPrefix; };
  QosSettings qs;
  Notifier n;
  Writer<msg::SwarmMetricsPubSubType> writer(a, topics::kMetrics, writerQos(TopicKind::Metrics, qs), &n);
  auto reader =
      std::make_unique<Reader<msg::SwarmMetricsPubSubType>>(b, topics::kMetrics, readerQos(TopicKind::Metrics, qs), &n);
  for (int i = 0; i < 250 && (writer.matched() < 1 || reader->matched() < 1); ++i)
    n.wait(n.generation(), std::chrono::milliseconds(20));
  ASSERT_EQ(writer.matched(), 1);
  EXPECT_TRUE(writer.matchedParticipants().contains(prefixOf(b)));
  EXPECT_FALSE(writer.matchedParticipants().contains(prefixOf(a)));
  EXPECT_EQ(reader->matchedParticipants().list(), std::vector{prefixOf(a)});
  reader.reset();
  for (int i = 0; i < 250 && writer.matched() > 0; ++i) n.wait(n.generation(), std::chrono::milliseconds(20));
  ASSERT_EQ(writer.matched(), 0);
  EXPECT_FALSE(writer.matchedParticipants().contains(prefixOf(b)));
  EXPECT_TRUE(writer.matchedParticipants().list().empty());
}

}  // namespace
}  // namespace grf::dds

namespace grf::dds {
namespace {

// What an agent writes is in its robot's partition, and a sample's robot id must be its writer's.
TEST(AgentPartitions, OneSpellingPerRobotAndNothingElse) {
  EXPECT_EQ(topics::agentPartition(7), "grf.robot.7");
  EXPECT_EQ(topics::robotOfAgentPartition("grf.robot.7"), 7);
  EXPECT_EQ(topics::robotOfAgentPartition("grf.robot.0"), 0);
  EXPECT_EQ(topics::robotOfAgentPartition("grf.robot.4294967295"), 4294967295LL);
  for (const char* bad : {"grf.robot.", "grf.robot.07", "grf.robot.7a", "grf.robot.-1", "grf.robots.1", "grf.robot.*",
                          "grf.robot.12345678901", "grf.robot.4294967296", "", "robot.7"}) {
    EXPECT_EQ(topics::robotOfAgentPartition(bad), -1) << bad;
  }
}

TEST(WriterRobots, ASampleMayCarryOnlyItsWritersRobot) {
  eprosima::fastrtps::rtps::GUID_t a, b, c;
  a.guidPrefix.value[0] = 0xa1;
  a.entityId.value[3] = 0x03;
  b.guidPrefix.value[0] = 0xb2;
  c.guidPrefix.value[0] = 0xc3;
  auto& registry = WriterRobots::instance();
  registry.note(a, {topics::agentPartition(4)});
  registry.note(b, {topics::agentPartition(4), topics::agentPartition(5)});  // two robots: nobody's
  registry.note(c, {"grf.robots.0"});                                        // not an agent partition
  const eprosima::fastrtps::rtps::InstanceHandle_t ha(a), hb(b), hc(c), unknown;
  EXPECT_EQ(registry.robotOf(ha), 4);
  EXPECT_EQ(registry.robotOf(hb), -1);
  EXPECT_EQ(registry.robotOf(hc), -1);
  EXPECT_EQ(registry.robotOf(unknown), -1);
  EXPECT_EQ(checkWriter(Reject::None, ha, 4), Reject::None);
  EXPECT_EQ(checkWriter(Reject::None, ha, 3), Reject::ForeignWriter);
  EXPECT_EQ(checkWriter(Reject::NonFinite, ha, 3), Reject::NonFinite);  // the content's verdict first
  EXPECT_EQ(checkWriter(Reject::None, unknown, 0), Reject::ForeignWriter);
  RejectCounters counters;
  counters.add(Reject::ForeignWriter);
  EXPECT_EQ(counters.foreign_writer, 1u);
  EXPECT_EQ(counters.summary(), "received 1, rejected 1 (foreign-writer 1)");
  // A writer seen again in another partition follows it.
  registry.note(a, {topics::agentPartition(6)});
  EXPECT_EQ(registry.robotOf(ha), 6);
}

}  // namespace
}  // namespace grf::dds
