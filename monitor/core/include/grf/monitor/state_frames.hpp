#pragma once
// The frames of a swarm without a world (grf-monitor --onboard): onboard agents publish their own
// state on grf/state at every tick of the wall clock (grf/agent/onboard.hpp: step = floor(unix
// time x rate_hz)), and the monitor makes one frame per step of them. No DDS here: the shell
// validates the samples and records the frames this hands out.
//  - Recording starts once every robot was heard; its first frame is the step of the newest state
//    then, less the lag.
//  - Frame t is due once every robot gave a state of step t or later (complete), or a state of step
//    t + lag or later came from anyone (given up). A robot without a state of step t is there with
//    its latest earlier one, marked stale.
//  - Frames go in step order, one per step, also for steps nobody spoke at (all stale), unless the
//    whole swarm was silent for more than max_gap steps: those are skipped (and counted), so that a
//    swarm stopped for an hour does not make an hour of stale frames.
//  - A state of a step already recorded (late) only updates the robot's latest state.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "grf/types.hpp"

namespace grf::monitor {

struct StateFramesSettings {
  std::uint32_t robots = 0;
  std::uint64_t lag = 2;       ///< a frame waits at most this many steps for its last states
  std::uint64_t max_gap = 50;  ///< silences longer than this (steps) are skipped, not filled
};

struct StateFramesCounters {
  std::uint64_t states = 0;         ///< states taken
  std::uint64_t late = 0;           ///< ... of a step already recorded
  std::uint64_t frames = 0;         ///< frames handed out
  std::uint64_t complete = 0;       ///< ... with every robot's state of that step
  std::uint64_t stale_poses = 0;    ///< robot-frames filled from an earlier state
  std::uint64_t skipped_steps = 0;  ///< steps skipped after a long silence
};

class StateFrames {
 public:
  explicit StateFrames(const StateFramesSettings& settings);

  /// A validated state of robot `id` (< robots) of step `step`.
  void onState(std::uint32_t id, std::uint64_t step, const RobotState& state);

  /// The next frame when one is due: `out` gets every robot (index = id) and the frame's step,
  /// `stale` which robots are not of that step. False when none is due.
  bool next(SwarmState& out, std::vector<bool>& stale);

  bool started() const { return next_.has_value(); }
  /// The step of the first frame (once started).
  std::optional<std::uint64_t> firstStep() const { return first_; }
  /// The robots never heard yet, by increasing id.
  std::vector<std::uint32_t> unheard() const;
  const StateFramesCounters& counters() const { return counters_; }

 private:
  struct Known {
    bool heard = false;
    std::uint64_t step = 0;
    RobotState state;
  };
  bool due(std::uint64_t t) const;
  void absorbBefore(std::uint64_t t);  // pending states of steps < t become the latest ones

  StateFramesSettings s_;
  std::vector<Known> latest_;  // the latest state of each robot taken into a frame (or late)
  std::vector<bool> heard_;
  std::map<std::uint64_t, std::vector<std::optional<RobotState>>> pending_;  // steps >= next_
  std::optional<std::uint64_t> next_, first_;
  std::uint64_t newest_ = 0;
  StateFramesCounters counters_;
};

}  // namespace grf::monitor
