// Confidence intervals on known inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "statistics.hpp"

namespace grf::experiments {
namespace {

TEST(Statistics, StudentQuantilesMatchTables) {
  EXPECT_NEAR(studentQuantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(studentQuantile(0.975, 10), 2.2281, 1e-4);
  EXPECT_NEAR(studentQuantile(0.995, 99), 2.6264, 1e-4);
  EXPECT_NEAR(studentQuantile(0.995, 9), 3.2498, 1e-4);
  EXPECT_NEAR(studentQuantile(0.025, 10), -2.2281, 1e-4);
  EXPECT_NEAR(studentQuantile(0.995, 1e6), 2.5758, 1e-3);  // tends to the normal quantile
}

TEST(Statistics, MeanIntervalByHand) {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};  // mean 5, sample sd 2.138
  const Interval i = meanInterval(v, 0.95);
  EXPECT_DOUBLE_EQ(i.centre, 5.0);
  const double half = 2.3646 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);
  EXPECT_NEAR(i.high - i.centre, half, 1e-3);
  EXPECT_NEAR(i.centre - i.low, half, 1e-3);
  const Interval one = meanInterval({3.0}, 0.99);
  EXPECT_EQ(one.low, 3.0);
  EXPECT_EQ(one.high, 3.0);
}

TEST(Statistics, MedianIntervalUsesBinomialRanks) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  const Interval i = medianInterval(v, 0.99);
  EXPECT_DOUBLE_EQ(i.centre, 50.5);
  // n = 100 at 99 %: order statistics 37 and 64.
  EXPECT_EQ(i.low, 37.0);
  EXPECT_EQ(i.high, 64.0);
  const Interval small = medianInterval({5, 1, 3}, 0.99);  // too few: the widest, x(1)..x(n)
  EXPECT_EQ(small.centre, 3.0);
  EXPECT_EQ(small.low, 1.0);
  EXPECT_EQ(small.high, 5.0);
}

}  // namespace
}  // namespace grf::experiments
