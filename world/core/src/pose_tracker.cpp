#include "grf/world/pose_tracker.hpp"

namespace grf::world {

PoseTracker::PoseTracker(std::uint32_t robots, double pose_timeout_s)
    : robots_(robots),
      timeout_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(pose_timeout_s))) {}

PoseVerdict PoseTracker::onPose(std::uint32_t robot, const Pose2& pose, std::int64_t stamp_ns,
                                Clock::time_point received) {
  Robot& r = robots_[robot];
  // Out of order only while the last pose is fresh: once it is stale, a source whose clock went
  // back (a restarted tracker, another publisher) is taken, or one bad stamp far in the future
  // would freeze the robot for good.
  if (r.seen && stamp_ns <= r.stamp_ns && received - r.received <= timeout_) {
    ++counters_.out_of_order;
    return PoseVerdict::OutOfOrder;
  }
  if (r.seen && stamp_ns <= r.stamp_ns) ++counters_.clock_resets;
  r.seen = true;
  r.pose = pose;
  r.stamp_ns = stamp_ns;
  r.received = received;
  ++counters_.accepted;
  return PoseVerdict::Accepted;
}

bool PoseTracker::allSeen(std::vector<std::uint32_t>* missing) const {
  bool all = true;
  for (std::uint32_t i = 0; i < size(); ++i) {
    if (robots_[i].seen) continue;
    all = false;
    if (missing) missing->push_back(i);
  }
  return all;
}

bool PoseTracker::fresh(std::uint32_t robot, Clock::time_point now) const {
  const Robot& r = robots_[robot];
  return r.seen && now - r.received <= timeout_;
}

}  // namespace grf::world
