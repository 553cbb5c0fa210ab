#pragma once
// An agent's state as it reports it on grf/status: Starting until its endpoints are matched,
// then Running; Stale while its inputs have stopped for longer than stale_after_s (the command
// deadline in real time, the command timeout in lock-step), Running again at the next input;
// Stopping as it leaves. No DDS, no clock of its own: the shell passes the time.

#include <chrono>
#include <optional>

#include "grf/agent_state.hpp"

namespace grf::agent {

class Lifecycle {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Change { None, BecameStale, Recovered };

  explicit Lifecycle(double stale_after_s) : stale_after_s_(stale_after_s) {}

  AgentState state() const { return state_; }
  /// The state changed since the last status sample (markReported()).
  bool changed() const { return changed_; }
  void markReported() { changed_ = false; }

  /// The endpoints are matched: a Starting agent is Running.
  void endpointsMatched();
  /// An input of the run came at `now`.
  void noteInput(Clock::time_point now);
  /// Time passing: a Running agent without input for stale_after_s is Stale, and the reverse.
  Change check(Clock::time_point now);
  /// The agent leaves.
  void stopping() { set(AgentState::Stopping); }

  /// When the inputs would turn stale (none before the first input, or unless Running).
  std::optional<Clock::time_point> staleAt() const;
  double staleAfterSeconds() const { return stale_after_s_; }

 private:
  void set(AgentState s);

  double stale_after_s_;
  AgentState state_ = AgentState::Starting;
  bool changed_ = true;  // the first status sample says Starting
  std::optional<Clock::time_point> last_input_;
};

}  // namespace grf::agent
