#pragma once
// Onboard agents (grf-agent --onboard): the agent runs on its robot's companion computer, with
// no world and no ground station. It takes its own pose from the robot's ROS 2 topic, its
// neighbours from its peers' grf/state (peer mode: PeerNeighbourhood), and sends its command to
// the robot's driver as a Twist. No DDS here: the shell (agent/onboard_node.cpp) hands over
// validated poses and the time, and publishes what this decides.
//
// The rules:
//  - Steps: no world numbers them, so the wall clock does. Step k is the interval
//    [k / rate_hz, (k + 1) / rate_hz) seconds after the Unix epoch (grf/wall_steps.hpp): agents on hosts
//    whose clocks agree (NTP, chrony) agree on step numbers without talking to each other; a
//    clock off by e seconds shifts its steps by e * rate_hz. Peers' states of up to
//    PeerNeighbourhood::kPeerStaleSteps older steps still count, so a clock error of a few
//    milliseconds costs nothing at 10-20 Hz.
//  - The own pose: a pose whose header stamp is not newer than the last accepted one is dropped
//    (reordered or repeated), unless it comes from another writer (a restarted driver may start
//    its stamps again). A pose is fresh for robots.pose_timeout_s after it arrived here (the
//    arrival on this host's monotonic clock, not its stamp: the driver's clock may not be this
//    host's).
//  - What the agent shows its peers: the controlled point (grf::controlledPoint: the look-ahead
//    point of a differential-drive base), moving with the velocity the last command gives it
//    (grf::controlledVelocity: the wheel limit included; zero after a stop).
//  - Safety on board: the robot is sent a zero Twist while its pose is stale or never came (each
//    time the pose goes stale is counted and logged once), while it is outside the arena unless
//    its command leads back in, and while a neighbour is closer than the stop distance unless its
//    command leads away from every such neighbour (the last two let it recover by itself). And
//    a zero Twist when the agent leaves.

#include <chrono>
#include <cstdint>
#include <optional>

#include "grf/drive.hpp"
#include "grf/neighbourhood.hpp"
#include "grf/robot_interface.hpp"
#include "grf/types.hpp"
#include "grf/wall_steps.hpp"

namespace grf::agent {

struct OnboardSettings {
  RobotParams robot;
  std::uint32_t id = 0;
  std::uint32_t group = 0;
  double arena_half_width = 1.0;  ///< the arena is [-W, W]^2
  double stop_distance = 0.1;     ///< grf::stopDistance(robots, metrics.robot_radius)
};

enum class PoseVerdict { Accepted, NotNewer };

/// Why the robot was sent a zero Twist instead of the controller's velocity.
enum class StopReason { None, NoPose, StalePose, Arena, Proximity, Leaving };
const char* stopReasonName(StopReason r);

struct OnboardCounters {
  std::uint64_t poses = 0;            ///< own poses accepted
  std::uint64_t poses_not_newer = 0;  ///< own poses dropped: stamp not newer than the last
  std::uint64_t pose_timeouts = 0;    ///< times the pose went stale (each one logged once)
  std::uint64_t commands = 0;         ///< Twists of the controller's velocity
  std::uint64_t stops = 0;            ///< zero Twists sent by a safety stop (every reason)
  std::uint64_t arena_stops = 0;      ///< ... of which outside the arena
  std::uint64_t proximity_stops = 0;  ///< ... of which too close to a neighbour
};

class OnboardPilot {
 public:
  using Clock = std::chrono::steady_clock;
  enum class PoseChange { None, BecameStale, Recovered };

  explicit OnboardPilot(const OnboardSettings& settings);

  /// The robot's pose from its topic, stamped `stamp_ns` (its header), arrived at `received`;
  /// `new_writer`: from another writer than the last accepted pose.
  PoseVerdict onPose(const Pose2& pose, std::int64_t stamp_ns, Clock::time_point received, bool new_writer);
  /// Time passing: BecameStale once when the pose gets older than pose_timeout_s, Recovered
  /// once when a fresh pose came after that.
  PoseChange check(Clock::time_point now);

  bool seen() const { return seen_; }
  bool fresh(Clock::time_point now) const;
  /// When the latest pose turns stale (none before the first pose).
  std::optional<Clock::time_point> staleAt() const;
  /// Age of the latest pose at `now`, in seconds (0 before the first).
  double poseAge(Clock::time_point now) const;
  const Pose2& pose() const { return pose_; }

  /// This robot as its peers see it (grf/state): the controlled point of the latest pose, with
  /// the velocity the last command gives it there. Before the first pose: the origin.
  RobotState own() const;

  /// The Twist for the controller's velocity `u` computed from neighbourhood `nb` (its
  /// neighbours' relative positions): the robot's base command, or zero and why (a safety
  /// stop). Either way it is the last command from now on.
  struct Command {
    BaseCommand base;
    StopReason stop = StopReason::None;
  };
  Command command(Vec2 u, const Neighbourhood& nb, Clock::time_point now);
  /// A zero Twist (a tick without a fresh pose, or the agent leaving): the last command from
  /// now on. Counted as a stop unless `why` is Leaving.
  Command stop(StopReason why);
  /// The stop a command for `u` would get from the pose's freshness, the arena and the
  /// neighbours (None: it may go).
  StopReason safety(Vec2 u, const Neighbourhood& nb, Clock::time_point now) const;

  const BaseCommand& lastCommand() const { return last_; }
  const OnboardCounters& counters() const { return counters_; }

 private:
  OnboardSettings s_;
  bool seen_ = false;
  bool stale_reported_ = false;
  Pose2 pose_;
  std::int64_t stamp_ns_ = 0;
  Clock::time_point received_{};
  BaseCommand last_;
  OnboardCounters counters_;
};

}  // namespace grf::agent
