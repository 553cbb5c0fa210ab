#include "grf/agent/onboard.hpp"

#include "grf/motion_stops.hpp"

#include <cmath>

namespace grf::agent {

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::NoPose: return "no pose yet";
    case StopReason::StalePose: return "stale pose";
    case StopReason::Arena: return "outside the arena";
    case StopReason::Proximity: return "too close to a neighbour";
    case StopReason::Leaving: return "leaving";
  }
  return "?";
}

OnboardPilot::OnboardPilot(const OnboardSettings& settings) : s_(settings) {}

PoseVerdict OnboardPilot::onPose(const Pose2& pose, std::int64_t stamp_ns, Clock::time_point received,
                                 bool new_writer) {
  if (seen_ && !new_writer && stamp_ns <= stamp_ns_) {
    ++counters_.poses_not_newer;
    return PoseVerdict::NotNewer;
  }
  pose_ = pose;
  stamp_ns_ = stamp_ns;
  received_ = received;
  seen_ = true;
  ++counters_.poses;
  return PoseVerdict::Accepted;
}

bool OnboardPilot::fresh(Clock::time_point now) const {
  return seen_ && std::chrono::duration<double>(now - received_).count() <= s_.robot.pose_timeout_s;
}

std::optional<OnboardPilot::Clock::time_point> OnboardPilot::staleAt() const {
  if (!seen_) return std::nullopt;
  return received_ +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s_.robot.pose_timeout_s));
}

double OnboardPilot::poseAge(Clock::time_point now) const {
  return seen_ ? std::chrono::duration<double>(now - received_).count() : 0.0;
}

OnboardPilot::PoseChange OnboardPilot::check(Clock::time_point now) {
  if (!seen_) return PoseChange::None;
  const bool is_fresh = fresh(now);
  if (!is_fresh && !stale_reported_) {
    stale_reported_ = true;
    ++counters_.pose_timeouts;
    return PoseChange::BecameStale;
  }
  if (is_fresh && stale_reported_) {
    stale_reported_ = false;
    return PoseChange::Recovered;
  }
  return PoseChange::None;
}

RobotState OnboardPilot::own() const {
  RobotState r;
  r.id = s_.id;
  r.group = s_.group;
  if (!seen_) return r;
  r.position = controlledPoint(s_.robot, pose_);
  r.velocity = controlledVelocity(s_.robot, pose_, last_);
  return r;
}

StopReason OnboardPilot::safety(Vec2 u, const Neighbourhood& nb, Clock::time_point now) const {
  if (!seen_) return StopReason::NoPose;
  if (!fresh(now)) return StopReason::StalePose;
  // Outside the arena: only a command that leads back in on every axis it is out on.
  const Vec2 p = controlledPoint(s_.robot, pose_);
  if (leavesArena(p, u, s_.arena_half_width)) return StopReason::Arena;
  // Too close to a neighbour: only a command that brings it closer to none of them.
  for (const Neighbour& n : nb.neighbours) {
    if (approachesTooClose(n.rel_position, u, s_.stop_distance)) return StopReason::Proximity;
  }
  return StopReason::None;
}

OnboardPilot::Command OnboardPilot::command(Vec2 u, const Neighbourhood& nb, Clock::time_point now) {
  const StopReason why = safety(u, nb, now);
  if (why != StopReason::None) return stop(why);
  last_ = toBaseCommand(s_.robot, pose_, u);
  ++counters_.commands;
  return {last_, StopReason::None};
}

OnboardPilot::Command OnboardPilot::stop(StopReason why) {
  last_ = BaseCommand{};
  if (why != StopReason::Leaving) ++counters_.stops;
  if (why == StopReason::Arena) ++counters_.arena_stops;
  if (why == StopReason::Proximity) ++counters_.proximity_stops;
  return {last_, why};
}

}  // namespace grf::agent
