// The lock-step resend schedule (grf/resend_timer.hpp): what it learns from clean steps and
// when it says a resend is due.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grf/resend_timer.hpp"

namespace grf {
namespace {

TEST(ResendTimer, BeforeAnySampleUsesTheInitialTimeout) {
  ResendTimerSettings s;
  s.initial_s = 0.004;
  ResendTimer t(s);
  EXPECT_EQ(t.samples(), 0u);
  EXPECT_DOUBLE_EQ(t.roundTripTimeout(), 0.004);
  EXPECT_DOUBLE_EQ(t.silenceTimeout(), 0.004);
  EXPECT_DOUBLE_EQ(t.dueAfter(0, 0.0), 0.004);
}

TEST(ResendTimer, FirstSampleSetsMeanAndHalfDeviation) {
  ResendTimer t;
  t.addStep(0.002, 0.0005);
  // RFC 6298: srtt = r, rttvar = r / 2, rto = srtt + 4 rttvar = 3 r.
  EXPECT_DOUBLE_EQ(t.smoothedRoundTrip(), 0.002);
  EXPECT_DOUBLE_EQ(t.roundTripTimeout(), 0.006);
  // The silence: mean + 2 deviations = 2 x the first sample.
  EXPECT_DOUBLE_EQ(t.silenceTimeout(), 0.001);
}

TEST(ResendTimer, SteadySamplesConvergeAndTheDeviationShrinks) {
  ResendTimer t;
  for (int k = 0; k < 200; ++k) t.addStep(0.001, 0.0004);
  EXPECT_NEAR(t.smoothedRoundTrip(), 0.001, 1e-9);
  EXPECT_NEAR(t.roundTripTimeout(), 0.001, 1e-6);
  EXPECT_NEAR(t.silenceTimeout(), 0.0004, 1e-6);
}

TEST(ResendTimer, JitterWidensTheTimeouts) {
  ResendTimer steady, jittery;
  for (int k = 0; k < 100; ++k) {
    steady.addStep(0.002, 0.0005);
    jittery.addStep(k % 2 ? 0.001 : 0.003, k % 2 ? 0.0002 : 0.0008);
  }
  EXPECT_NEAR(steady.smoothedRoundTrip(), jittery.smoothedRoundTrip(), 2e-4);
  EXPECT_GT(jittery.roundTripTimeout(), steady.roundTripTimeout() + 0.002);
  EXPECT_GT(jittery.silenceTimeout(), steady.silenceTimeout() + 0.0003);
}

TEST(ResendTimer, TimeoutsStayWithinFloorAndCap) {
  ResendTimerSettings s;
  s.min_timeout_s = 0.0003;
  s.max_timeout_s = 0.05;
  ResendTimer fast(s), slow(s);
  for (int k = 0; k < 50; ++k) {
    fast.addStep(1e-6, 1e-7);
    slow.addStep(10.0, 5.0);
  }
  EXPECT_DOUBLE_EQ(fast.roundTripTimeout(), 0.0003);
  EXPECT_DOUBLE_EQ(fast.silenceTimeout(), 0.0003);
  EXPECT_DOUBLE_EQ(slow.roundTripTimeout(), 0.05);
  EXPECT_DOUBLE_EQ(slow.silenceTimeout(), 0.05) << "the silence never exceeds the round-trip timeout";
}

TEST(ResendTimer, IgnoresInvalidSamples) {
  ResendTimer t;
  t.addStep(0.002, 0.001);
  const double rto = t.roundTripTimeout();
  t.addStep(-1.0, 0.001);
  t.addStep(std::numeric_limits<double>::quiet_NaN(), 0.001);
  t.addStep(0.002, std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.samples(), 1u);
  EXPECT_DOUBLE_EQ(t.roundTripTimeout(), rto);
}

TEST(ResendTimer, DueAtTheSilenceOrTheRoundTripWhicheverComesFirst) {
  ResendTimer t;
  for (int k = 0; k < 200; ++k) t.addStep(0.004, 0.001);  // rto ~4 ms, silence ~1 ms
  // Right after the send: the silence comes first.
  EXPECT_NEAR(t.dueAfter(0, 0.0), 0.001, 1e-6);
  // Answers kept coming until 3.5 ms after the send: only 0.5 ms of the round trip is left.
  EXPECT_NEAR(t.dueAfter(0, 0.0035), 0.0005, 1e-6);
  // Past the round trip already: due now.
  EXPECT_DOUBLE_EQ(t.dueAfter(0, 0.01), 0.0);
}

TEST(ResendTimer, SteadyResendsThenDoublingUpToTheCap) {
  ResendTimerSettings s;
  s.steady_resends = 3;
  s.max_timeout_s = 0.1;
  ResendTimer t(s);
  for (int k = 0; k < 200; ++k) t.addStep(0.002, 0.002);
  const double base = t.dueAfter(0, 0.0);
  EXPECT_NEAR(base, 0.002, 1e-6);
  EXPECT_DOUBLE_EQ(t.dueAfter(1, 0.0), base);
  EXPECT_DOUBLE_EQ(t.dueAfter(2, 0.0), base);
  EXPECT_NEAR(t.dueAfter(3, 0.0), 2 * base, 1e-9);
  EXPECT_NEAR(t.dueAfter(4, 0.0), 4 * base, 1e-9);
  EXPECT_DOUBLE_EQ(t.dueAfter(40, 0.0), 0.1) << "capped";
  EXPECT_DOUBLE_EQ(t.dueAfter(1000, 0.0), 0.1) << "no overflow far out";
}

TEST(ResendTimer, WithoutSilenceOnlyTheRoundTripCounts) {
  ResendTimerSettings s;
  s.on_silence = false;
  ResendTimer t(s);
  for (int k = 0; k < 200; ++k) t.addStep(0.004, 0.001);
  EXPECT_NEAR(t.dueAfter(0, 0.0), 0.004, 1e-6);
  EXPECT_NEAR(t.dueAfter(0, 0.001), 0.003, 1e-6);
}

}  // namespace
}  // namespace grf
