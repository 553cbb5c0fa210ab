// The bridge's safety stops (run.mode bridge), applied to every robot's command each tick
// before it goes to the robot. A robot is stopped (zero velocity) while:
//   - its pose is stale (older than robots.pose_timeout_s) or never came;
//   - its agent is silent (no command within run.command_deadline_s; the Roster decides);
//   - it is outside the arena, unless its command leads back in;
//   - its command brings it closer to another robot that is nearer than the stop distance.
// The last two (grf/motion_stops.hpp, shared with onboard agents) let a stopped robot recover
// by itself instead of freezing the swarm. Each stop is
// an event when it begins and when it ends (logged by the shell) and is counted. DDS-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grf/types.hpp"

namespace grf::world {

enum class StopReason : std::uint8_t { None, StalePose, SilentAgent, Arena, Proximity };
const char* stopReasonName(StopReason r);

struct SafetySettings {
  std::uint32_t robots = 0;
  double arena_half_width = 1.0;
  double stop_distance = 0.1;  ///< centre to centre (of the controlled points)
};

struct SafetyEvent {
  std::uint32_t robot = 0;
  StopReason reason = StopReason::None;  ///< the stop that began, or the one that ended
  bool began = true;
  std::string detail;
};

struct SafetyCounters {
  std::uint64_t stale_pose_stops = 0;  ///< stops begun, by reason
  std::uint64_t silent_agent_stops = 0;
  std::uint64_t arena_stops = 0;
  std::uint64_t proximity_stops = 0;
  std::uint64_t stopped_robot_ticks = 0;  ///< robot-ticks sent zero by a safety stop
};

/// What the safety stops look at for one robot in one tick.
struct RobotCheck {
  Vec2 point;              ///< its controlled point (grf::controlledPoint of the latest pose)
  bool pose_fresh = true;  ///< PoseTracker::fresh
  bool agent_silent = false;
};

class BridgeSafety {
 public:
  explicit BridgeSafety(const SafetySettings& settings);

  /// Zeroes the commands of the robots that must stop (commands[i] is robot i's world-frame
  /// velocity) and appends the stops that began or ended to `events`.
  void apply(const std::vector<RobotCheck>& robots, std::vector<Vec2>& commands, std::vector<SafetyEvent>& events);
  /// The same for robot `i` alone (a command forwarded as soon as it comes); true when it passes.
  bool applyOne(std::uint32_t i, const std::vector<RobotCheck>& robots, Vec2& command,
                std::vector<SafetyEvent>& events);

  StopReason state(std::uint32_t robot) const { return state_[robot]; }
  const SafetyCounters& counters() const { return counters_; }

 private:
  StopReason decide(std::uint32_t i, const std::vector<RobotCheck>& robots, Vec2 command, std::string& detail) const;

  SafetySettings settings_;
  std::vector<StopReason> state_;
  SafetyCounters counters_;
};

}  // namespace grf::world
