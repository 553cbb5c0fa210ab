#pragma once
// The world's roster: which robots take part in the run and what each one is told to do.
// No DDS here. The world's shell validates each sample (dds/validate.hpp) and hands it over
// as a plain struct with the time it arrived; the roster decides:
//  - presence: an agent appears (grf/status), leaves, or goes silent; a robot joins at the
//    start of a step, never in the middle of one;
//  - lock-step: which command answers the current step, which is a repeat, stale or ahead;
//    when a robot whose agent gave no sign of life for run.command_timeout_s is stopped;
//  - real time: which commands are fresh enough (run.command_deadline_s) to move a robot;
//  - two live agents commanding one robot (two processes with one --id);
//  - for the copy policy, which robots answered the first transmission of the last step.

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grf/agent_state.hpp"
#include "grf/types.hpp"

namespace grf::world {

using Clock = std::chrono::steady_clock;

/// Identifies a command's writer (the DDS publication handle's bytes); all zero: unknown.
using WriterId = std::array<std::uint8_t, 16>;

/// How a robot takes part in a lock-step run.
enum class Presence {
  Absent,  ///< no agent (never seen, exiting, or its liveliness lapsed): stopped, not waited for
  Active,  ///< waited for every step, up to run.command_timeout_s
  Silent,  ///< its agent is alive but missed the timeout: stopped, not waited for, until it answers
};

const char* presenceName(Presence p);

struct RosterSettings {
  std::uint32_t robots = 0;
  bool lockstep = true;
  double command_timeout_s = 1.0;   ///< lock-step: silence after which a robot is stopped
  double command_deadline_s = 0.5;  ///< real time: age after which a command no longer moves a robot
};

/// A grf/cmd sample that passed validation (the robot id is a robot of the run).
struct CommandSample {
  std::uint32_t robot = 0;
  std::uint64_t step = 0;
  std::uint8_t transmission = 0;  ///< which transmission of the step's input it answers
  Vec2 velocity;
  WriterId writer{};
};

/// What became of a command.
struct CommandVerdict {
  enum class Kind {
    Accepted,     ///< counted (lock-step: the answer of the current step, a late one, or a repeat)
    StaleStep,    ///< older than a step this robot already answered: dropped
    AheadOfStep,  ///< lock-step: for a step the world has not reached: dropped
  };
  Kind kind = Kind::Accepted;
  bool awaited = false;             ///< lock-step: the awaited answer of the current step, first copy
  bool first_transmission = false;  ///< ... and it answers the step's first transmission
  std::string detail;               ///< for a dropped command: why, for the reject log
};

/// What the roster counted, for the world's report.
struct RosterCounters {
  std::uint64_t stopped_robot_steps = 0;  ///< robot-steps integrated with zero velocity
  std::uint64_t timeouts = 0;             ///< lock-step: robots stopped at the command timeout
  std::uint64_t deadline_stops = 0;       ///< real time: robots stopped for want of a fresh command
  std::uint64_t rejoins = 0;              ///< robots whose agent answered again after being stopped
  std::uint64_t duplicate_agents = 0;     ///< robots commanded by two live agents at once
};

/// The result of a liveness check at the command timeout.
struct LivenessCheck {
  std::vector<std::uint32_t> silent;  ///< stopped now: no sign of life for the timeout
  std::vector<std::uint32_t> alive;   ///< not answered, but alive: waited for
  Clock::time_point next;             ///< when the next check is due
};

class Roster {
 public:
  explicit Roster(const RosterSettings& settings);

  // ---- inputs ------------------------------------------------------------------------------
  /// A validated command, arrived at `now`; `world_step` is the step the world is at.
  CommandVerdict onCommand(const CommandSample& c, std::uint64_t world_step, Clock::time_point now);
  /// A validated grf/status sample.
  void onStatus(std::uint32_t robot, AgentState state, Clock::time_point now);
  /// The agent is gone (it said it is stopping, or its liveliness lapsed).
  void onAgentGone(std::uint32_t robot, const char* why);

  // ---- the run -----------------------------------------------------------------------------
  /// The run starts (every agent present, or the wait is over): robots that appear from now on
  /// join at the next step, and every robot has a whole command timeout from `now`.
  void start(Clock::time_point now);
  bool started() const { return started_; }
  /// Lock-step: step t begins; robots that are back join it.
  void beginStep(std::uint64_t t);
  /// Every Active robot has its command of the current step.
  bool commandsDone() const;
  /// Lock-step: no command is awaited any more (the final step, when only the monitor is).
  void awaitNothing();
  /// Active robots whose command of the current step is still missing (to be sent their input again).
  template <class F>
  void forEachAwaited(F f) const {
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (robots_[i].presence == Presence::Active && !robots_[i].have_cmd) f(i);
    }
  }
  /// Lock-step, at the command timeout: stops the robots whose agents gave no sign of life.
  LivenessCheck checkLiveness(std::uint64_t t, Clock::time_point now);
  /// Lock-step, once the current step is over: of the robots sent the previous step's input,
  /// how many answered its first transmission ({sent, answered}, for CopyPolicy).
  std::pair<std::uint32_t, std::uint32_t> firstAnswersOfPreviousStep();
  /// Lock-step: the velocities to integrate (zero where no command came).
  void lockStepCommands(std::vector<Vec2>& out);
  /// Real time: the velocities to integrate at `now` (zero where the command is too old).
  void realTimeCommands(std::uint64_t step, Clock::time_point now, std::vector<Vec2>& out);
  /// Real time, after a pause of `paused`: the commands are as fresh as when it began (a pause is
  /// not run time; without this every robot would be stopped for want of a fresh command).
  void shiftCommandTimes(Clock::duration paused);

  // ---- queries -----------------------------------------------------------------------------
  /// Every robot Active; the others go to `missing` (if given).
  bool allActive(std::vector<std::uint32_t>* missing = nullptr) const;
  Presence presence(std::uint32_t robot) const { return robots_[robot].presence; }
  bool joinsNextStep(std::uint32_t robot) const { return robots_[robot].join_next_step; }
  bool hasCommand(std::uint32_t robot) const { return robots_[robot].have_cmd; }
  /// Real time: robots not stopped for want of a fresh command.
  std::uint32_t moving() const;
  /// Real time: the robot is stopped for want of a fresh command (its agent is silent or gone).
  bool commandStale(std::uint32_t robot) const { return robots_[robot].stopped; }
  /// The step of the robot's latest accepted command, if any.
  std::optional<std::uint64_t> lastCommandStep(std::uint32_t robot) const { return robots_[robot].last_cmd_step; }
  const RosterCounters& counters() const { return counters_; }
  std::uint32_t size() const { return n_; }

 private:
  struct Robot {
    Presence presence = Presence::Absent;
    bool join_next_step = false;  // becomes Active at the start of the next step
    // The command of the current step (lock-step) or the latest command (real time).
    bool have_cmd = false;
    Vec2 cmd;
    std::optional<std::uint64_t> last_cmd_step;
    Clock::time_point cmd_time{};
    bool stopped = false;     // real time: stopped for want of a fresh command
    bool moved_once = false;  // real time: has had a fresh command once
    // The command writers last seen for this robot. A restarted agent is a new writer once; two
    // agents with the same id alternate, which is how they are told apart.
    std::optional<WriterId> writer, previous_writer;
    bool duplicate_reported = false;
    // Lock-step: the last sign of life of its agent (a command of any step, or a status sample).
    // The command timeout stops a robot whose agent has been silent that long; a live agent
    // whose samples were lost is waited for (and sent its input again), so loss never changes
    // the run.
    Clock::time_point last_heard{};
    // Lock-step: its answer to the first transmission of the current (previous) step came
    // (the previous step's answers may still come, late, during this one).
    bool first_answered = false;
    bool previous_first_answered = false;
    bool previous_sent = false;  // it was Active in the previous step
  };

  void noteWriter(Robot& rb, std::uint32_t id, const WriterId& writer);

  std::uint32_t n_;
  RosterSettings settings_;
  std::vector<Robot> robots_;
  bool started_ = false;
  RosterCounters counters_;
};

/// "3, 5, 8" (at most `max` ids, then how many in all), for log lines.
std::string idList(const std::vector<std::uint32_t>& ids, std::size_t max = 12);

}  // namespace grf::world
