#pragma once
// How many copies of each lock-step input a world sends over a lossy link, and asks back of
// each answer. The per-step topics are best-effort and the world repairs a loss by resending
// (resend_timer.hpp), but a repair costs a silence timeout and a round trip: with 18 agents at
// 5 % loss, 86 % of the steps needed one and the run went at 0.45x its lossless pace (issue 8,
// measured). Sending each datagram k times makes a round trip fail with 1 - (1 - p^k)^2 instead
// of 1 - (1 - p)^2, at the price of k - 1 more datagrams that reach an agent already awake.
//
// The policy learns the one-way loss p of a datagram from the fraction q of robots whose answer
// to a step's first transmission came back (with k copies each way, q = (1 - p^k)^2, so
// p = (1 - sqrt(q))^(1/k)), smoothed over steps, and picks k from it. A lossless link keeps
// k = 1: nothing changes there.

#include <cstdint>

namespace grf {

struct CopyPolicySettings {
  int max_copies = 3;              ///< most copies of one datagram
  double two_copies_from = 0.015;  ///< one-way loss from which 2 copies are sent
  double three_copies_from = 0.2;  ///< ... and 3
  double gain = 1.0 / 16.0;        ///< smoothing of the answered fraction, per step
  double hysteresis = 0.7;         ///< fewer copies only once the loss is below this x the threshold
};

class CopyPolicy {
 public:
  explicit CopyPolicy(CopyPolicySettings settings = {});

  /// One lock-step step: `sent` robots were sent their input, `first_answered` of them
  /// answered its first transmission (any copy). Steps with nothing sent are ignored.
  void addStep(std::uint32_t sent, std::uint32_t first_answered);

  /// Copies of each first transmission (and of each answer) to send now: 1 ... max_copies.
  int copies() const { return copies_; }
  /// The learnt one-way loss of a datagram, 0 ... 1.
  double loss() const { return loss_; }

 private:
  CopyPolicySettings s_;
  double answered_ = 1.0;  // smoothed fraction of first transmissions answered
  double loss_ = 0.0;
  int copies_ = 1;
};

}  // namespace grf
