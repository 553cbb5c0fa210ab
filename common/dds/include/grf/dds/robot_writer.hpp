#pragma once
// RobotWriter: a per-robot topic (grf/sensing, grf/pose) written to a swarm, with one DDS writer
// per robot partition (topics::robotPartition: why, there), so that each writer filters for at
// most topics::kRobotsPerPartition readers; each on its block's hub participant (hubs.hpp).

#include <cstdint>
#include <memory>
#include <vector>

#include "grf/dds/hubs.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/topics.hpp"

namespace grf::dds {

template <class PubSubType>
class RobotWriter {
 public:
  using Sample = typename PubSubType::type;

  RobotWriter(ParticipantHubs& hubs, const char* topic_name, const eprosima::fastdds::dds::DataWriterQos& qos,
              std::uint32_t robots, Notifier* notifier = nullptr)
      : robots_(robots) {
    const std::uint32_t count = topics::partitionCount(robots);
    writers_.reserve(count);
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t block = blockOf(k * topics::kRobotsPerPartition);
      writers_.push_back(std::make_unique<Writer<PubSubType>>(hubs.forBlock(block), topic_name, qos, notifier,
                                                              topics::partitionName(k)));
    }
  }

  /// Publishes robot `robot`'s sample in its partition; false when DDS refuses it or `robot` is
  /// not a robot of the swarm.
  bool write(std::uint32_t robot, const Sample& sample) {
    return robot < robots_ && writers_[topics::partitionIndex(robot)]->write(sample);
  }

  /// Matched readers, over every partition.
  int matched() const { return matchedOverAll(writers_); }

 private:
  std::uint32_t robots_;
  std::vector<std::unique_ptr<Writer<PubSubType>>> writers_;
};

}  // namespace grf::dds
