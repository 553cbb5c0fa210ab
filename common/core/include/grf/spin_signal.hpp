// A one-to-many start signal for the simulation's phases: the main thread posts a phase and
// goes on at once; each worker waits until it sees a phase later than the last it took. Unlike
// a barrier, the poster never waits for the others to arrive, so a worker still busy with work
// it started early (Simulation's early start) does not hold the main thread up. Waiters spin
// briefly before sleeping (spinWaitWhileEqual).
#pragma once

#include <atomic>
#include <cstdint>

#include "grf/spin_wait.hpp"

namespace grf {

class SpinSignal {
 public:
  // Everything written before post() is visible to a waiter that wait() returned to.
  void post() {
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
  }

  // Returns the generation once it differs from `seen` (the value this waiter returned last,
  // or 0 before the first post).
  std::uint32_t wait(std::uint32_t seen) const { return spinWaitWhileEqual(generation_, seen); }

 private:
  alignas(64) std::atomic<std::uint32_t> generation_{0};
};

}  // namespace grf
