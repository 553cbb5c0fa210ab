// Waiting for a 32-bit atomic to leave a value, as the simulation's per-step synchronisation
// does (SpinBarrier, SpinSignal): spin briefly, then sleep in the atomic's wait, since waking a
// sleeping thread costs tens of microseconds on a virtual machine, a large part of a step.
#pragma once

#include <atomic>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace grf {

// Returns the atomic's first value other than `old` (acquire).
inline std::uint32_t spinWaitWhileEqual(const std::atomic<std::uint32_t>& value, std::uint32_t old) {
  constexpr int kSpins = 4000;  // about 50 us
  for (int i = 0; i < kSpins; ++i) {
    const std::uint32_t now = value.load(std::memory_order_acquire);
    if (now != old) return now;
#if defined(__x86_64__)
    _mm_pause();
#endif
  }
  for (;;) {
    const std::uint32_t now = value.load(std::memory_order_acquire);
    if (now != old) return now;
    value.wait(old, std::memory_order_acquire);
  }
}

}  // namespace grf
