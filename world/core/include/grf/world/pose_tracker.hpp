// The bridge's view of the real robots (run.mode bridge): each robot's latest pose from its
// ROS 2 topic, when it came, and whether it is fresh enough to act on. DDS-free.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "grf/drive.hpp"

namespace grf::world {

enum class PoseVerdict { Accepted, OutOfOrder };

struct PoseCounters {
  std::uint64_t accepted = 0;
  std::uint64_t out_of_order = 0;  ///< a stamp not newer than the robot's last fresh one (dropped)
  std::uint64_t clock_resets = 0;  ///< an older stamp taken because the last pose was stale
};

class PoseTracker {
 public:
  using Clock = std::chrono::steady_clock;

  PoseTracker(std::uint32_t robots, double pose_timeout_s);

  /// A pose of `robot` stamped `stamp_ns` (its header), received at `received`. Samples whose
  /// stamp is not newer than the last accepted one are dropped (a reordered or repeated sample),
  /// unless that one is stale by now (the source's clock went back: it is followed).
  PoseVerdict onPose(std::uint32_t robot, const Pose2& pose, std::int64_t stamp_ns, Clock::time_point received);

  bool seen(std::uint32_t robot) const { return robots_[robot].seen; }
  /// Every robot has a pose; the others go to `missing` (if given).
  bool allSeen(std::vector<std::uint32_t>* missing = nullptr) const;
  /// Its latest pose came within the timeout.
  bool fresh(std::uint32_t robot, Clock::time_point now) const;
  const Pose2& pose(std::uint32_t robot) const { return robots_[robot].pose; }
  Clock::time_point received(std::uint32_t robot) const { return robots_[robot].received; }
  const PoseCounters& counters() const { return counters_; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(robots_.size()); }

 private:
  struct Robot {
    bool seen = false;
    Pose2 pose;
    std::int64_t stamp_ns = 0;
    Clock::time_point received{};
  };
  std::vector<Robot> robots_;
  Clock::duration timeout_;
  PoseCounters counters_;
};

}  // namespace grf::world
