#pragma once
// When a lock-step world re-sends a step's inputs to the robots (and the monitor) that have
// not answered yet. The per-step topics are best-effort; the world repairs a loss by sending
// that input again. Too late and a lossy link stalls every step (a fixed 100 ms made 5 % loss
// cost 100x); too early and a loaded machine is flooded with copies.
//
// A step's answers come in a burst. The timer learns two figures from the answers to a step's
// first transmissions (commands echo the transmission they answer, so this holds in steps with
// resends too, as TCP's timestamps lift Karn's ambiguity), smoothed as TCP smooths round trips
// (RFC 6298: value + 4 x deviation for the round trip, + 2 x for the silence): the round trip of
// the whole step (inputs out to the last first answer) and the longest silence within it (before
// the first answer, or between two). A resend is due when the world has heard nothing for that
// silence (the answers still missing are most likely lost), and at the latest one step round
// trip after the previous send. A few resends come at that pace (random loss is not congestion),
// later ones back off by doubling up to a
// cap, so a dead agent costs little. On a loaded machine the answers come slower and the
// silences grow with them, so the resends slow down by themselves.

#include <cstdint>

namespace grf {

struct ResendTimerSettings {
  double min_timeout_s = 0.0003;  ///< floor of both timeouts (the scheduler's grain)
  double max_timeout_s = 0.1;     ///< cap of both timeouts and of every backed-off interval
  double initial_s = 0.002;       ///< both timeouts before the first sample (a loopback step round trip)
  int steady_resends = 6;         ///< resends at the learnt pace before backing off
  /// Resend after a silence. Off where answers do not come in one burst (peer mode: each agent
  /// first waits for its neighbours' states), leaving the round-trip bound alone.
  bool on_silence = true;
};

class ResendTimer {
 public:
  explicit ResendTimer(ResendTimerSettings settings = {});

  /// One step's answers before its first resend: the time from the inputs going out to the last
  /// of them, and the longest silence among them (from the inputs to the first answer, or
  /// between two answers). Non-finite or negative values are ignored.
  void addStep(double round_trip_s, double longest_silence_s);

  /// Seconds after `reference` at which resend number k (0-based) is due, where `reference` is
  /// the later of the previous send (the inputs themselves for k = 0) and the last answer.
  /// `since_previous_send_s` is how long ago that previous send was: the round-trip bound counts
  /// from it.
  double dueAfter(int k, double since_previous_send_s) const;

  double roundTripTimeout() const { return rto_; }
  double silenceTimeout() const { return silence_timeout_; }
  double smoothedRoundTrip() const { return srtt_; }
  std::uint64_t samples() const { return samples_; }

 private:
  ResendTimerSettings s_;
  double srtt_ = 0.0, rttvar_ = 0.0, rto_;
  double ssil_ = 0.0, silvar_ = 0.0, silence_timeout_;
  std::uint64_t samples_ = 0;
};

}  // namespace grf
