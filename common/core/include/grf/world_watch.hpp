#pragma once
// How an agent or the monitor follows the world of its run: found, running, lost (its world
// stopped being alive without ending the run: killed, crashed, cut off), back (a world of the
// same run is alive again: a restarted world resumes the run), ended (the world said so), or
// given up (lost for longer than the wait). No DDS here: the node feeds it what its grf/world
// reader sees (samples and the writer's liveliness) and acts on the changes it reports.

#include <chrono>
#include <optional>
#include <string>

namespace grf {

class WorldWatch {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Change { None, Found, Lost, Back, Ended, Replaced, GaveUp };

  /// `wait_s`: how long a lost world may take to come back.
  explicit WorldWatch(double wait_s) : wait_s_(wait_s) {}

  /// A valid grf/world sample of run `run_id`; `ended` when it says the run is over.
  Change onWorldInfo(const std::string& run_id, bool ended, Clock::time_point now);
  /// Whether the grf/world writer is alive now (its liveliness); call on every change or poll.
  Change onAlive(bool alive, Clock::time_point now);
  /// Time passing: GaveUp once a lost world has not come back within the wait.
  Change poll(Clock::time_point now);

  bool found() const { return run_id_.has_value(); }
  bool lost() const { return lost_since_.has_value() && !over(); }
  bool over() const { return ended_ || replaced_ || gave_up_; }
  bool ended() const { return ended_; }
  bool gaveUp() const { return gave_up_; }
  const std::string& runId() const { return *run_id_; }
  /// Seconds since the world was lost (0 when it is not).
  double lostFor(Clock::time_point now) const;
  double waitSeconds() const { return wait_s_; }
  /// What a change means, in the same words for every process that follows a world ("" for
  /// None and Found); the process adds what it does about it.
  std::string describe(Change c) const;

 private:
  double wait_s_;
  std::optional<std::string> run_id_;
  bool alive_ = false;
  bool ended_ = false, replaced_ = false, gave_up_ = false;
  std::optional<Clock::time_point> lost_since_;
};

}  // namespace grf
