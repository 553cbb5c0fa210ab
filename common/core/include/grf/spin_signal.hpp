// A one-to-many start signal for the simulation's phases: the main thread posts a phase and
// goes on at once; each worker waits until it sees a phase later than the last it took. Unlike
// a barrier, the poster never waits for the others to arrive, so a worker still busy with work
// it started early (Simulation's early start) does not hold the main thread up. Spins briefly
// before sleeping, for the reason SpinBarrier does.
#pragma once

#include <atomic>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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
  std::uint32_t wait(std::uint32_t seen) const {
    for (int i = 0; i < kSpins; ++i) {
      const std::uint32_t now = generation_.load(std::memory_order_acquire);
      if (now != seen) return now;
#if defined(__x86_64__)
      _mm_pause();
#endif
    }
    for (;;) {
      const std::uint32_t now = generation_.load(std::memory_order_acquire);
      if (now != seen) return now;
      generation_.wait(seen, std::memory_order_acquire);
    }
  }

 private:
  static constexpr int kSpins = 4000;  // about 50 us
  alignas(64) std::atomic<std::uint32_t> generation_{0};
};

}  // namespace grf
