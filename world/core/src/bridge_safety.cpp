#include "grf/world/bridge_safety.hpp"

#include <cmath>

#include <fmt/format.h>

#include "grf/motion_stops.hpp"

namespace grf::world {

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::StalePose: return "stale pose";
    case StopReason::SilentAgent: return "silent agent";
    case StopReason::Arena: return "outside the arena";
    case StopReason::Proximity: return "too close to another robot";
  }
  return "?";
}

BridgeSafety::BridgeSafety(const SafetySettings& settings)
    : settings_(settings), state_(settings.robots, StopReason::None) {}

StopReason BridgeSafety::decide(std::uint32_t i, const std::vector<RobotCheck>& robots, Vec2 u,
                                std::string& detail) const {
  const RobotCheck& me = robots[i];
  if (!me.pose_fresh) return StopReason::StalePose;
  if (me.agent_silent) return StopReason::SilentAgent;
  const double w = settings_.arena_half_width;
  const Vec2 p = me.point;
  if (leavesArena(p, u, w)) {
    detail = fmt::format("at ({:.3f}, {:.3f}), the arena is [-{}, {}]^2", p.x, p.y, w, w);
    return StopReason::Arena;
  }
  for (std::uint32_t j = 0; j < robots.size(); ++j) {
    if (j == i) continue;
    const Vec2 rel = robots[j].point - p;
    if (approachesTooClose(rel, u, settings_.stop_distance)) {
      detail = fmt::format("robot {} at {:.3f} m (stop distance {} m)", j, std::sqrt(rel.x * rel.x + rel.y * rel.y),
                           settings_.stop_distance);
      return StopReason::Proximity;
    }
  }
  return StopReason::None;
}

void BridgeSafety::apply(const std::vector<RobotCheck>& robots, std::vector<Vec2>& commands,
                         std::vector<SafetyEvent>& events) {
  for (std::uint32_t i = 0; i < settings_.robots; ++i) {
    if (!applyOne(i, robots, commands[i], events)) ++counters_.stopped_robot_ticks;
  }
}

bool BridgeSafety::applyOne(std::uint32_t i, const std::vector<RobotCheck>& robots, Vec2& command,
                            std::vector<SafetyEvent>& events) {
  std::string detail;
  const StopReason now = decide(i, robots, command, detail);
  const StopReason before = state_[i];
  if (now != before) {
    if (before != StopReason::None) events.push_back({i, before, false, {}});
    if (now != StopReason::None) {
      events.push_back({i, now, true, detail});
      switch (now) {
        case StopReason::StalePose: ++counters_.stale_pose_stops; break;
        case StopReason::SilentAgent: ++counters_.silent_agent_stops; break;
        case StopReason::Arena: ++counters_.arena_stops; break;
        case StopReason::Proximity: ++counters_.proximity_stops; break;
        case StopReason::None: break;
      }
    }
    state_[i] = now;
  }
  if (now == StopReason::None) return true;
  command = {0.0, 0.0};
  return false;
}

}  // namespace grf::world
