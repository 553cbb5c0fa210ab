// SpinSignal: each post is seen once by every waiter, with what was written before it, and the
// poster does not wait for a waiter that is busy elsewhere.
#include "grf/spin_signal.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "grf/spin_barrier.hpp"

namespace grf {
namespace {

TEST(SpinSignal, EveryPostIsTakenOnceWithWhatPrecededIt) {
  // The simulation's protocol: the poster writes a phase's input, posts, and meets the waiters
  // at a barrier when they are done; each waiter adds the input to its own sum.
  constexpr int kPhases = 2000;
  constexpr unsigned kWaiters = 3;
  SpinSignal signal;
  SpinBarrier done(kWaiters + 1);
  std::atomic<bool> stop{false};
  int input = 0;  // plain: the signal and the barrier order its writes and reads
  std::vector<long> sums(kWaiters, 0), taken(kWaiters, 0);
  std::vector<std::thread> waiters;
  for (unsigned w = 0; w < kWaiters; ++w) {
    waiters.emplace_back([&, w] {
      std::uint32_t seen = 0;
      for (;;) {
        seen = signal.wait(seen);
        if (stop.load()) return;
        sums[w] += input;
        ++taken[w];
        done.arriveAndWait();
      }
    });
  }
  long expected = 0;
  for (int p = 1; p <= kPhases; ++p) {
    input = p;
    expected += p;
    signal.post();
    done.arriveAndWait();
  }
  stop.store(true);
  signal.post();
  for (auto& t : waiters) t.join();
  for (unsigned w = 0; w < kWaiters; ++w) {
    EXPECT_EQ(taken[w], kPhases) << "waiter " << w;
    EXPECT_EQ(sums[w], expected) << "waiter " << w;
  }
}

TEST(SpinSignal, PostingDoesNotWaitForABusyWaiter) {
  // The waiter is held before it waits; the poster's posts all return meanwhile, and the waiter
  // then sees a later generation than the one it had (it takes the phases it missed as one).
  SpinSignal signal;
  std::atomic<bool> release{false};
  std::atomic<std::uint32_t> got{0};
  std::thread waiter([&] {
    while (!release.load()) std::this_thread::yield();
    got.store(signal.wait(0));
  });
  for (int p = 0; p < 5; ++p) signal.post();
  release.store(true);
  waiter.join();
  EXPECT_EQ(got.load(), 5u);
}

TEST(SpinSignal, AWaiterSleepsUntilThePost) {
  // Past its spins the waiter sleeps in the atomic's wait; a post still wakes it.
  SpinSignal signal;
  std::atomic<std::uint32_t> got{0};
  std::thread waiter([&] { got.store(signal.wait(0)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // longer than the spins, not a condition
  EXPECT_EQ(got.load(), 0u);
  signal.post();
  waiter.join();
  EXPECT_EQ(got.load(), 1u);
}

}  // namespace
}  // namespace grf
