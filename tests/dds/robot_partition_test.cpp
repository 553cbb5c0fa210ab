// The robot partitions of grf/sensing and grf/pose (topics.hpp, robot_writer.hpp): which
// partition a robot is in, and that a RobotWriter delivers each robot's sample to that robot's
// filtered reader in its partition only, through a real participant.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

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
using topics::kRobotsPerPartition;

TEST(RobotPartition, ConsecutiveBlocks) {
  EXPECT_EQ(topics::partitionIndex(0), 0u);
  EXPECT_EQ(topics::partitionIndex(kRobotsPerPartition - 1), 0u);
  EXPECT_EQ(topics::partitionIndex(kRobotsPerPartition), 1u);
  EXPECT_EQ(topics::robotPartition(2 * kRobotsPerPartition + 3), "grf.robots.2");
  EXPECT_NE(topics::robotPartition(0), topics::robotPartition(kRobotsPerPartition));
}

TEST(RobotPartition, CountsCoverTheSwarm) {
  EXPECT_EQ(topics::partitionCount(1), 1u);
  EXPECT_EQ(topics::partitionCount(kRobotsPerPartition), 1u);
  EXPECT_EQ(topics::partitionCount(kRobotsPerPartition + 1), 2u);
  EXPECT_EQ(topics::partitionCount(300), (300 + kRobotsPerPartition - 1) / kRobotsPerPartition);
  for (std::uint32_t robots : {1u, 15u, 16u, 17u, 150u, 300u}) {
    std::uint32_t total = 0;
    for (std::uint32_t k = 0; k < topics::partitionCount(robots); ++k) {
      const std::uint32_t in = topics::robotsInPartition(k, robots);
      EXPECT_GE(in, 1u) << robots << " robots, partition " << k;
      EXPECT_LE(in, kRobotsPerPartition);
      total += in;
    }
    EXPECT_EQ(total, robots);
    EXPECT_EQ(topics::robotsInPartition(topics::partitionCount(robots), robots), 0u);
  }
}

// A filtered Sensing reader for robot `id` in partition `partition`.
struct SensingReader {
  SensingReader(Participant& p, std::uint32_t id, const std::string& partition, const QosSettings& qs, Notifier& n)
      : reader(p,
               p.filteredTopic(p.topic<msg::SensingPubSubType>(topics::kSensing),
                               "grf/sensing/robot" + std::to_string(id) + "/" + partition, "robot_id = %0",
                               {std::to_string(id)}),
               readerQos(TopicKind::Sensing, qs), &n, {}, partition) {}
  std::vector<std::uint32_t> takeIds() {
    std::vector<std::uint32_t> ids;
    msg::Sensing s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader.take(s, info)) {
      if (info.valid_data) ids.push_back(s.robot_id());
    }
    return ids;
  }
  Reader<msg::SensingPubSubType> reader;
};

TEST(RobotWriter, EachRobotsSampleReachesItsPartitionOnly) {
  const std::uint32_t robots = 2 * kRobotsPerPartition + 5;  // three partitions, the last one short
  ParticipantHubs hubs({"udp", 231, "grf-robot-partition-test", -1, Role::World}, robots);  // udp: one participant
  ASSERT_EQ(hubs.size(), 1u);
  Participant& p = hubs.main();
  QosSettings qs;
  qs.robots = robots;
  Notifier n;
  const std::uint32_t a = 3, b = kRobotsPerPartition + 4, c = robots - 1;
  SensingReader ra(p, a, topics::robotPartition(a), qs, n);
  SensingReader rb(p, b, topics::robotPartition(b), qs, n);
  SensingReader rc(p, c, topics::robotPartition(c), qs, n);
  SensingReader wrong(p, b, topics::robotPartition(a), qs, n);  // robot b's filter, robot a's partition
  RobotWriter<msg::SensingPubSubType> writer(hubs, topics::kSensing, writerQos(TopicKind::Sensing, qs), robots, &n);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  // Both sides: a reader drops a best-effort sample of a writer it has not matched yet.
  auto matched = [&] {
    return writer.matched() == 4 && ra.reader.matched() == 1 && rb.reader.matched() == 1 && rc.reader.matched() == 1;
  };
  while (!matched() && std::chrono::steady_clock::now() < deadline)
    n.wait(n.generation(), std::chrono::milliseconds(20));
  ASSERT_EQ(writer.matched(), 4) << "one reader per partition, and the misplaced one in a's";
  ASSERT_TRUE(matched()) << "readers matched: " << ra.reader.matched() << rb.reader.matched() << rc.reader.matched();
  msg::Sensing s;
  for (std::uint32_t id = 0; id < robots; ++id) {
    s.robot_id(id);
    s.step(7);
    ASSERT_TRUE(writer.write(id, s));
  }
  s.robot_id(robots);
  EXPECT_FALSE(writer.write(robots, s)) << "a robot past the swarm has no partition";
  std::vector<std::uint32_t> got_a, got_b, got_c;
  for (int i = 0; i < 500 && (got_a.empty() || got_b.empty() || got_c.empty()); ++i) {
    for (auto id : ra.takeIds()) got_a.push_back(id);
    for (auto id : rb.takeIds()) got_b.push_back(id);
    for (auto id : rc.takeIds()) got_c.push_back(id);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(got_a, std::vector<std::uint32_t>{a});
  EXPECT_EQ(got_b, std::vector<std::uint32_t>{b});
  EXPECT_EQ(got_c, std::vector<std::uint32_t>{c});
  // Everything for b went through the writer of b's partition: the misplaced reader never
  // matched it (what it could have had arrived with a's, which it received by now).
  EXPECT_TRUE(wrong.takeIds().empty());
}

}  // namespace
}  // namespace grf::dds
