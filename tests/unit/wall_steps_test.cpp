// The wall clock's step numbers (grf/wall_steps.hpp), which onboard agents on different hosts and
// the monitor that records them share.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "grf/wall_steps.hpp"

namespace grf {
namespace {

TEST(WallSteps, StepIsTheWallClockTimesTheRate) {
  const WallSteps s(10.0);
  EXPECT_EQ(s.stepAt(0), 0u);
  EXPECT_EQ(s.stepAt(-5), 0u) << "before the epoch: step 0";
  EXPECT_EQ(s.stepAt(99'999'999), 0u);
  EXPECT_EQ(s.stepAt(100'000'000), 1u);
  // 2026-12-17T04:00:00Z at 10 Hz, and 1 ns before the next tenth of a second.
  EXPECT_EQ(s.stepAt(1'797'480'000'000'000'000), 17'974'800'000u);
  EXPECT_EQ(s.stepAt(1'797'480'000'099'999'999), 17'974'800'000u);
  EXPECT_EQ(s.stepAt(1'797'480'000'100'000'000), 17'974'800'001u);
  EXPECT_EQ(WallSteps(20.0).stepAt(1'797'480'000'050'000'000), 35'949'600'001u);
}

// Every step starts where stepAt says it does, at every rate (including ones whose period is not a
// whole number of nanoseconds), today and in a century.
TEST(WallSteps, StartOfAgreesWithStepAtAtEveryBoundary) {
  for (const double rate : {1.0, 3.0, 7.3, 10.0, 12.5, 20.0, 50.0, 333.0, 1000.0}) {
    const WallSteps s(rate);
    for (const std::int64_t origin :
         {std::int64_t{1'797'480'000'000'000'000}, std::int64_t{4'900'000'000'000'000'000}}) {
      const std::uint64_t first = s.stepAt(origin);
      for (std::uint64_t k = first; k < first + 2000; ++k) {
        const std::int64_t t = s.startOf(k);
        ASSERT_EQ(s.stepAt(t), k) << "rate " << rate << " step " << k;
        ASSERT_EQ(s.stepAt(t - 1), k - 1) << "rate " << rate << " step " << k;
      }
    }
  }
  EXPECT_EQ(WallSteps(10.0).startOf(17'974'800'001u), 1'797'480'000'100'000'000);
}

// Two hosts whose clocks differ by e agree on the step except within e of a boundary.
TEST(WallSteps, HostsWithClocksAFewMillisecondsApartMostlyAgree) {
  const WallSteps s(10.0);
  const std::int64_t e = 3'000'000;  // 3 ms
  int same = 0, total = 0;
  for (std::int64_t t = 1'797'480'000'000'000'000; t < 1'797'480'010'000'000'000; t += 1'000'000) {
    ++total;
    const std::uint64_t a = s.stepAt(t), b = s.stepAt(t + e);
    ASSERT_LE(b - a, 1u);
    same += a == b;
  }
  EXPECT_EQ(total - same, total * 3 / 100) << "differ exactly while one clock is past a boundary and the other not";
}

TEST(WallSteps, RejectsARateThatIsNotPositive) {
  EXPECT_THROW(WallSteps{0.0}, std::invalid_argument);
  EXPECT_THROW(WallSteps{-10.0}, std::invalid_argument);
  EXPECT_THROW(WallSteps{std::nan("")}, std::invalid_argument);
  EXPECT_THROW(WallSteps{std::numeric_limits<double>::infinity()}, std::invalid_argument);
}

}  // namespace
}  // namespace grf
