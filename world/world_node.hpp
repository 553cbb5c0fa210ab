// grf-world: the body and the senses of the swarm over DDS (architecture.md, "world").
// Integrates the kinematics and emulates each robot's sensing with the core's code
// (initialState, SensingModel, integrate), publishes grf/world, grf/sensing, grf/swarm (grf/pose in peer mode), and
// takes the agents' commands from grf/cmd, in lock-step or in real time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "grf/scenario.hpp"

namespace grf::world {

struct WorldOptions {
  bool monitor = false;         ///< lock-step: wait for the monitor's metrics of every step
  double wait_agents_s = 30.0;  ///< how long to wait for every agent before starting anyway
  std::string run_id;           ///< empty: <scenario>-<seed>-<pid>
  double status_lease_s = 1.5;  ///< liveliness lease requested on grf/status
  bool quiet = false;           ///< no per-second progress log
  /// Where the state is saved at every step; when the file holds a checkpoint of this run id
  /// (a restarted world), the run resumes from it, bit for bit. Empty: none.
  std::string checkpoint;
  /// Where the run's report (WorldReport as JSON) is written at the end. Empty: none.
  std::string report;
  /// Fault injection for restart tests: the process dies (_exit 9, as kill -9 would leave it:
  /// nothing more written or published) right after saving the checkpoint of this step, before
  /// the step's samples go out, so that no agent has answered it. 0: never.
  std::uint64_t crash_after_checkpoint = 0;
};

/// Bridge runs: a summary of numbers (seconds).
struct LatencyStats {
  std::uint64_t count = 0;
  double mean_s = 0.0;
  double p50_s = 0.0;
  double p95_s = 0.0;
  double max_s = 0.0;
};

/// Bridge runs (run.mode bridge): the robots' side.
struct BridgeReport {
  std::uint64_t poses_accepted = 0;
  std::uint64_t poses_rejected = 0;      ///< unusable samples (non-finite, bad quaternion), dropped and counted
  std::uint64_t poses_out_of_order = 0;  ///< stamps not newer than the robot's last (dropped)
  std::uint64_t pose_clock_resets = 0;   ///< older stamps taken after the robot's pose went stale
  std::uint64_t commands_sent = 0;       ///< Twist samples written (each command as it comes, and every tick)
  std::uint64_t stale_pose_stops = 0;    ///< safety stops begun, by reason
  std::uint64_t silent_agent_stops = 0;
  std::uint64_t arena_stops = 0;
  std::uint64_t proximity_stops = 0;
  std::uint64_t stopped_robot_ticks = 0;  ///< robot-ticks commanded zero by a safety stop
  /// From the reception of the pose a command was computed from (the sensing of its step) to
  /// the Twist that carries it (sent as soon as the command comes).
  LatencyStats pose_to_command;
};

/// What the run did, for the closing report and tests.
struct WorldReport {
  std::uint64_t steps = 0;                ///< steps integrated
  std::uint64_t stopped_robot_steps = 0;  ///< robot-steps integrated with zero velocity (no command)
  std::uint64_t timeouts = 0;             ///< lock-step: robots that missed the command timeout
  std::uint64_t deadline_stops = 0;       ///< real-time: robots stopped because their command got too old
  std::uint64_t rejoins = 0;              ///< robots whose agent answered again after being stopped
  std::uint64_t monitor_timeouts = 0;     ///< lock-step --monitor: steps whose metrics did not come in time
  std::uint64_t resent_samples = 0;  ///< lock-step: inputs sent again to robots (or the monitor) that had not answered
  std::uint64_t resend_rounds = 0;   ///< lock-step: times the world re-sent a step's missing inputs
  std::uint64_t duplicate_agents = 0;  ///< robots commanded by two live agents at once (two processes with one --id)
  double wall_s = 0.0;
  double discovery_s = 0.0;  ///< from start until every agent (and the monitor) was present
  bool interrupted = false;
  bool ended_by_operator = false;           ///< an operator ended the run (grf/control)
  std::uint64_t operator_applied = 0;       ///< operator requests that changed something
  std::uint64_t operator_refused = 0;       ///< ... refused (another run, a bad robot id)
  std::uint64_t halted_robot_steps = 0;     ///< robot-steps commanded zero by the operator
  double paused_s = 0.0;                    ///< time the run spent paused
  std::optional<std::uint64_t> resumed_at;  ///< the step a restarted world resumed the run at
  std::optional<BridgeReport> bridge;       ///< bridge runs only
};

/// The report as one JSON object (what --report writes).
std::string reportJson(const WorldReport& r);

/// Runs the world until the scenario's steps are done or SIGINT/SIGTERM (app::stopRequested()).
/// Throws on setup errors (profile, participant, bounds).
WorldReport runWorld(const Scenario& scenario, const WorldOptions& options);

}  // namespace grf::world
