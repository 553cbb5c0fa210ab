#pragma once
// The participants of the world or the monitor: one per robot block with run.transport "star"
// (why: participant.hpp, at participantIdFor), one for everything with the other transports.
// Block 0's participant is the main one, which also carries the endpoints that are not per
// robot (grf/swarm, grf/metrics). HubWriter and HubReader are one topic's endpoint on each of
// them, used as one.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/topics.hpp"

namespace grf::dds {

/// Matched remote endpoints over several endpoints of one topic (unique_ptrs to Writer/Reader).
template <class Endpoints>
int matchedOverAll(const Endpoints& endpoints) {
  int n = 0;
  for (const auto& e : endpoints) n += e->matched();
  return n;
}

class ParticipantHubs {
 public:
  /// `main` describes block 0's participant (role World or Monitor; its id and index are set
  /// here). With transport "star", blocks 1.. of a swarm of `robots` get participants too.
  ParticipantHubs(ParticipantOptions main, std::uint32_t robots);
  /// Adds the participants of the blocks of a swarm of `robots` still missing (the monitor
  /// learns the swarm size from its main participant). Endpoints made before stay on the
  /// participants they were made on.
  void extendTo(std::uint32_t robots);

  Participant& main() { return *participants_.front(); }
  /// The participant serving robot block `block` (blockOf; the main one for a block past the last).
  Participant& forBlock(std::uint32_t block) { return *participants_[block < participants_.size() ? block : 0]; }
  /// Each participant once, main first.
  const std::vector<std::unique_ptr<Participant>>& all() const { return participants_; }
  std::size_t size() const { return participants_.size(); }

 private:
  ParticipantOptions main_;
  std::vector<std::unique_ptr<Participant>> participants_;
};

/// One writer of a topic that is not per robot (grf/world) on every hub participant: whoever
/// discovered any of them reads it.
template <class PubSubType>
class HubWriter {
 public:
  using Sample = typename PubSubType::type;
  HubWriter(ParticipantHubs& hubs, const char* topic_name, const eprosima::fastdds::dds::DataWriterQos& qos,
            Notifier* notifier = nullptr) {
    for (const auto& p : hubs.all())
      writers_.push_back(std::make_unique<Writer<PubSubType>>(*p, topic_name, qos, notifier));
  }
  /// Written on every participant; false when any refused it.
  bool write(const Sample& s) {
    bool ok = true;
    for (auto& w : writers_) ok = w->write(s) && ok;
    return ok;
  }
  /// Waits for each writer's readers in turn, `timeout_s` at most in all.
  bool waitForAcknowledgments(double timeout_s) {
    bool ok = true;
    for (auto& w : writers_) ok = w->waitForAcknowledgments(timeout_s / static_cast<double>(writers_.size())) && ok;
    return ok;
  }
  int matched() const { return matchedOverAll(writers_); }
  /// Whether a reader of `participant` is matched with any of the writers.
  bool readerMatchedIn(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
    for (const auto& w : writers_)
      if (w->matchedParticipants().contains(participant)) return true;
    return false;
  }

 private:
  std::vector<std::unique_ptr<Writer<PubSubType>>> writers_;
};

/// One reader of a topic on every hub participant (grf/cmd, grf/status: each agent writes to its
/// block's participant), taken as one.
template <class PubSubType>
class HubReader {
 public:
  using Sample = typename PubSubType::type;
  /// With `on_data`, data arriving at hub k's reader runs on_data(k) in that participant's DDS
  /// thread, holding that reader's lock: the callback must take from reader k only (take(k, ..)).
  /// Hubs receive in threads of their own, so taking another hub's reader there, under a lock
  /// that the other hub's callback also takes, would deadlock.
  /// `partition`: see Reader (topics::kAnyRobotPartition for grf/cmd and grf/status).
  HubReader(ParticipantHubs& hubs, const char* topic_name, const eprosima::fastdds::dds::DataReaderQos& qos,
            Notifier* notifier = nullptr, const std::function<void(std::size_t)>& on_data = {},
            const std::string& partition = {}) {
    for (std::size_t k = 0; k < hubs.all().size(); ++k) {
      std::function<void()> cb;
      if (on_data) cb = [on_data, k] { on_data(k); };
      readers_.push_back(
          std::make_unique<Reader<PubSubType>>(*hubs.all()[k], topic_name, qos, notifier, cb, partition));
    }
  }
  /// The next sample of any of the readers (valid data or an instance-state change). Only for
  /// readers without a callback.
  bool take(Sample& sample, eprosima::fastdds::dds::SampleInfo& info) {
    for (auto& r : readers_) {
      if (r->take(sample, info)) return true;
    }
    return false;
  }
  /// The next sample of hub `hub`'s reader.
  bool take(std::size_t hub, Sample& sample, eprosima::fastdds::dds::SampleInfo& info) {
    return hub < readers_.size() && readers_[hub]->take(sample, info);
  }
  int matched() const { return matchedOverAll(readers_); }
  /// The participants of the writers matched with any of the readers.
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> writerParticipants() const {
    std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> all;
    for (const auto& r : readers_)
      for (const auto& p : r->matchedParticipants().list()) all.push_back(p);
    return all;
  }

 private:
  std::vector<std::unique_ptr<Reader<PubSubType>>> readers_;
};

}  // namespace grf::dds
