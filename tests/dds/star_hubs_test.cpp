// The participant ids of a run and the star transport's hub participants (participant.hpp,
// hubs.hpp): ids never collide and stay within the ports, the world gives every robot block a
// participant, and an agent discovers its own block's participant only (real participants over
// UDP loopback).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <set>
#include <string>
#include <thread>

#include "GrfTypesPubSubTypes.h"
#include "grf/dds/hubs.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/robot_writer.hpp"
#include "grf/dds/topics.hpp"

namespace grf::dds {
namespace {

namespace msg = grf_msgs;
using Clock = std::chrono::steady_clock;
using grf::dds::kRobotsPerBlock;

TEST(ParticipantIds, UniqueForEveryProcessOfA300RobotRun) {
  const std::uint32_t robots = 300;
  std::set<std::int32_t> ids;
  for (std::uint32_t k = 0; k < blockCount(robots); ++k) {
    EXPECT_TRUE(ids.insert(participantIdFor(Role::World, k, 0)).second) << "world block " << k;
    EXPECT_TRUE(ids.insert(participantIdFor(Role::Monitor, k, 0)).second) << "monitor block " << k;
  }
  EXPECT_TRUE(ids.insert(participantIdFor(Role::Tool, 0, 0)).second);
  for (std::uint32_t r = 0; r < robots; ++r) EXPECT_TRUE(ids.insert(participantIdFor(Role::Agent, r, 0)).second) << r;
  // Block 0 keeps the ids of the small runs: world 0, monitor 1, tool 2, robot r 3 + r.
  EXPECT_EQ(participantIdFor(Role::World, 0, 0), 0);
  EXPECT_EQ(participantIdFor(Role::Monitor, 0, 0), 1);
  EXPECT_EQ(participantIdFor(Role::Agent, 0, 0), 3);
  EXPECT_EQ(participantIdFor(Role::Agent, kRobotsPerBlock - 1, 0), 2 + static_cast<std::int32_t>(kRobotsPerBlock));
}

// The names agents look for (peersNamed) are the ones the world and the monitor take.
TEST(ParticipantIds, NamesOfTheRunsProcesses) {
  EXPECT_EQ(participantName(Role::World), "grf-world");
  EXPECT_EQ(participantName(Role::Monitor), "grf-monitor");
  EXPECT_EQ(participantName(Role::Agent, 7), "grf-agent-7");
  EXPECT_EQ(participantName(Role::Tool), "grf-tool");
}

TEST(ParticipantIds, DomainSpanCoversTheLastAgentsPorts) {
  for (std::uint32_t robots : {1u, 50u, 114u, 115u, 150u, 233u, 234u, 300u}) {
    const std::uint32_t span = domainSpan(robots);
    const std::int32_t last = participantIdFor(Role::Agent, robots - 1, 0);
    EXPECT_LT(11 + 2 * last, static_cast<std::int32_t>(250 * span)) << robots;
    EXPECT_GE(11 + 2 * last, static_cast<std::int32_t>(250 * (span - 1))) << robots << ": span too large";
  }
  EXPECT_EQ(domainSpan(114), 1u);
  EXPECT_EQ(domainSpan(115), 2u);
}

TEST(ParticipantIds, PortsPastTheRangeAreAnError) {
  // 7400 + 250 d + 11 + 2 id > 65535 for d = 232 and robot 63 (id 66), not for robot 49 (id 52).
  EXPECT_THROW(participantIdFor(Role::Agent, 63, 232), DdsError);
  EXPECT_NO_THROW(participantIdFor(Role::Agent, 49, 232));
}

TEST(ParticipantHubs, OneParticipantPerBlockWithStarOnly) {
  ParticipantHubs udp({"udp", 226, "grf-hubs-test-udp", -1, Role::World}, 2 * kRobotsPerBlock + 1);
  EXPECT_EQ(udp.size(), 1u);
  EXPECT_EQ(&udp.forBlock(2), &udp.main());
  ParticipantHubs star({"star", 226, "grf-hubs-test-star", -1, Role::Monitor}, 0);
  EXPECT_EQ(star.size(), 1u);
  star.extendTo(2 * kRobotsPerBlock + 1);
  ASSERT_EQ(star.size(), 3u);
  EXPECT_EQ(star.forBlock(2).options().participant_id, participantIdFor(Role::Monitor, 2, 226));
  EXPECT_EQ(star.forBlock(2).options().name, "grf-hubs-test-star/2");
  star.extendTo(10);  // never shrinks
  EXPECT_EQ(star.size(), 3u);
}

// An agent's participant as grf-agent makes it in star mode.
Participant agentParticipant(std::uint32_t robot, std::uint32_t domain) {
  return Participant({"star", domain, "grf-agent-" + std::to_string(robot),
                      participantIdFor(Role::Agent, robot, domain), Role::Agent, robot});
}

template <class Pred>
bool waitFor(Notifier& n, Pred done, std::chrono::seconds limit = std::chrono::seconds(15)) {
  const auto deadline = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    n.wait(n.generation(), std::chrono::milliseconds(20));
  }
  return true;
}

TEST(ParticipantHubs, StarAgentsMeetOnlyTheirBlocksWorldParticipant) {
  const std::uint32_t domain = 225;
  const std::uint32_t robots = 2 * kRobotsPerBlock + 2;  // blocks 0, 1, 2
  QosSettings qs;
  qs.robots = robots;
  Notifier n;
  ParticipantHubs world({"star", domain, "grf-world", -1, Role::World}, robots);
  ASSERT_EQ(world.size(), 3u);
  HubWriter<msg::WorldInfoPubSubType> info_w(world, topics::kWorld, writerQos(TopicKind::World, qs), &n);
  RobotWriter<msg::SensingPubSubType> sensing_w(world, topics::kSensing, writerQos(TopicKind::Sensing, qs), robots, &n);
  HubReader<msg::VelocityCommandPubSubType> cmd_r(world, topics::kCmd, readerQos(TopicKind::Cmd, qs), &n, {},
                                                  topics::kAnyRobotPartition);

  const std::uint32_t a = 5, b = kRobotsPerBlock + 7;  // blocks 0 and 1
  Participant pa = agentParticipant(a, domain);
  Participant pb = agentParticipant(b, domain);
  Reader<msg::WorldInfoPubSubType> info_a(pa, topics::kWorld, readerQos(TopicKind::World, qs), &n);
  Reader<msg::WorldInfoPubSubType> info_b(pb, topics::kWorld, readerQos(TopicKind::World, qs), &n);
  auto* cft_b = pb.filteredTopic(pb.topic<msg::SensingPubSubType>(topics::kSensing),
                                 "grf/sensing/robot" + std::to_string(b), "robot_id = %0", {std::to_string(b)});
  Reader<msg::SensingPubSubType> sensing_b(pb, cft_b, readerQos(TopicKind::Sensing, qs), &n, {},
                                           topics::robotPartition(b));
  Writer<msg::VelocityCommandPubSubType> cmd_b(pb, topics::kCmd, writerQos(TopicKind::Cmd, qs), &n,
                                               topics::agentPartition(b));
  // Would match if the agents discovered each other.
  Writer<msg::RobotStatePubSubType> state_a(pa, topics::kState, writerQos(TopicKind::State, qs), &n,
                                            topics::agentPartition(a));
  Reader<msg::RobotStatePubSubType> state_b(pb, topics::kState, readerQos(TopicKind::State, qs), &n, {},
                                            topics::kAnyRobotPartition);

  ASSERT_TRUE(waitFor(n,
                      [&] {
                        // Both sides of every match: a best-effort sample written before its writer knows the
                        // reader goes nowhere.
                        return info_w.matched() == 2 && sensing_w.matched() == 1 && cmd_r.matched() == 1 &&
                               info_a.matched() >= 1 && info_b.matched() >= 1 && sensing_b.matched() == 1 &&
                               cmd_b.matched() == 1;
                      }))
      << "world info " << info_w.matched() << ", sensing " << sensing_w.matched() << ", cmd " << cmd_r.matched();
  // Each agent reads grf/world from one world participant: its block's.
  EXPECT_EQ(info_a.matched(), 1);
  EXPECT_EQ(info_b.matched(), 1);
  EXPECT_EQ(state_a.matched(), 0) << "agents of a star run must not discover each other";
  EXPECT_EQ(state_b.matched(), 0);

  // Data flows through block 1's participant both ways (best-effort: written again until it
  // arrives, as the lock-step protocol would).
  msg::Sensing s;
  s.robot_id(b);
  s.step(3);
  msg::VelocityCommand c;
  c.robot_id(b);
  c.step(3);
  msg::Sensing got;
  msg::VelocityCommand got_c;
  eprosima::fastdds::dds::SampleInfo si;
  bool have_s = false, have_c = false;
  for (int i = 0; i < 500 && !(have_s && have_c); ++i) {
    if (i % 10 == 0) {
      if (!have_s) {
        ASSERT_TRUE(sensing_w.write(b, s));
      }
      if (!have_c) {
        ASSERT_TRUE(cmd_b.write(c));
      }
    }
    while (!have_s && sensing_b.take(got, si)) have_s = si.valid_data && got.robot_id() == b && got.step() == 3;
    while (!have_c && cmd_r.take(got_c, si)) have_c = si.valid_data && got_c.robot_id() == b && got_c.step() == 3;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(have_s) << "robot " << b << "'s sensing through its block's world participant";
  EXPECT_TRUE(have_c) << "robot " << b << "'s command through its block's world participant";
  // Still no agent-to-agent match (each agent has long been discovered by its world participant).
  EXPECT_EQ(state_a.matched(), 0);
  EXPECT_EQ(info_a.matched(), 1);
}

}  // namespace
}  // namespace grf::dds
