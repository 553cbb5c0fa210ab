// A barrier for the simulation's per-step phases, which last a few hundred microseconds:
// threads spin briefly before sleeping (spinWaitWhileEqual).
#pragma once

#include <atomic>
#include <cstdint>

#include "grf/spin_wait.hpp"

namespace grf {

class SpinBarrier {
 public:
  explicit SpinBarrier(unsigned parties) : parties_(parties) {}

  void arriveAndWait() {
    const std::uint32_t generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == parties_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_acq_rel);
      generation_.notify_all();
      return;
    }
    spinWaitWhileEqual(generation_, generation);
  }

 private:
  const unsigned parties_;
  std::atomic<unsigned> arrived_{0};
  std::atomic<std::uint32_t> generation_{0};
};

}  // namespace grf
