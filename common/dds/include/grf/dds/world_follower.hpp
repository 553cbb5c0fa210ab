#pragma once
// How an agent and the monitor follow the world of their run over grf/world: one reader, every
// WorldInfo sample validated (its scenario must parse and agree with its counts), the world's
// comings and goings told by WorldWatch (found, lost, back, ended, replaced, given up), and a
// restarted world of the same run noticed (a new writer). The process decides what each change
// means for it.

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "GrfTypesPubSubTypes.h"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/validate.hpp"
#include "grf/obstacles.hpp"
#include "grf/scenario.hpp"
#include "grf/world_watch.hpp"

namespace grf::dds {

class WorldFollower {
 public:
  using Change = WorldWatch::Change;
  using OnChange = std::function<void(Change)>;

  /// What a take() saw.
  struct Taken {
    bool got = false;         ///< a new valid sample of the run followed
    bool first = false;       ///< ... the first one (the world was found)
    bool taken_over = false;  ///< another writer of the same run: a restarted world, which may resume earlier
  };

  /// `overrides` (--set) are applied to the world's scenario; `wait_s`: how long a lost world
  /// may take to come back.
  WorldFollower(Participant& participant, Notifier* notifier, std::vector<std::string> overrides, double wait_s);
  ~WorldFollower();
  WorldFollower(const WorldFollower&) = delete;
  WorldFollower& operator=(const WorldFollower&) = delete;

  /// Takes the samples there are; `on_change` hears every change of the world's state. A
  /// sample of another run (Replaced) is not followed.
  Taken take(const OnChange& on_change);
  /// The world's liveliness and time passing (a lost world given up).
  void poll(const OnChange& on_change);
  /// Waits until a world is found; false when `stop` is set first. Logs every 5 s.
  bool waitForWorld(const std::atomic<bool>& stop, const OnChange& on_change);

  /// The last sample followed (null before the world is found).
  const grf_msgs::WorldInfo* info() const { return info_.get(); }
  /// The run's scenario (the last sample's, with the overrides) and its obstacles.
  Scenario scenario() const;
  ObstacleSet obstacles() const;
  const WorldWatch& watch() const { return watch_; }
  const RejectCounters& counters() const { return guard_.counters(); }
  /// Deletes the reader (before the participant; not while holding a lock a callback takes).
  void close() { reader_.reset(); }

 private:
  Participant& participant_;
  std::vector<std::string> overrides_;
  WorldWatch watch_;
  InputGuard guard_;
  std::unique_ptr<Reader<grf_msgs::WorldInfoPubSubType>> reader_;
  std::unique_ptr<grf_msgs::WorldInfo> info_, in_;   // ~66 KB each: allocated once
  eprosima::fastdds::dds::InstanceHandle_t writer_;  // of the last sample followed
  Notifier* notifier_;
};

}  // namespace grf::dds
