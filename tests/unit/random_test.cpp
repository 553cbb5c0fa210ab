// Keyed random streams: repeatable, independent across keys, and correctly distributed.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "grf/random.hpp"

namespace grf {
namespace {

TEST(RandomStream, SameKeySameSequence) {
  RandomStream a(7, 3, 100, Purpose::Proposal), b(7, 3, 100, Purpose::Proposal);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.nextU64(), b.nextU64());
  RandomStream c(7, 3, 100, Purpose::Proposal), d(7, 3, 100, Purpose::Proposal);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(c.normal(), d.normal());
}

TEST(RandomStream, EveryKeyPartChangesTheStream) {
  std::set<std::uint64_t> firsts;
  firsts.insert(RandomStream(1, 2, 3, Purpose::Proposal, 0).nextU64());
  firsts.insert(RandomStream(2, 2, 3, Purpose::Proposal, 0).nextU64());
  firsts.insert(RandomStream(1, 3, 3, Purpose::Proposal, 0).nextU64());
  firsts.insert(RandomStream(1, 2, 4, Purpose::Proposal, 0).nextU64());
  firsts.insert(RandomStream(1, 2, 3, Purpose::Accept, 0).nextU64());
  firsts.insert(RandomStream(1, 2, 3, Purpose::Proposal, 1).nextU64());
  // Swapped parts must not collide either.
  firsts.insert(RandomStream(1, 3, 2, Purpose::Proposal, 0).nextU64());
  EXPECT_EQ(firsts.size(), 7u);
}

TEST(RandomStream, UniformInUnitInterval) {
  RandomStream r(1, 0, 0, Purpose::Accept);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(RandomStream, NormalMomentsAndTails) {
  RandomStream r(11, 0, 0, Purpose::Proposal);
  const int n = 1000000;
  double s1 = 0, s2 = 0, s4 = 0;
  int within1 = 0, beyond3 = 0, beyond_r = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    within1 += std::fabs(x) < 1.0;
    beyond3 += std::fabs(x) > 3.0;
    beyond_r += std::fabs(x) > 3.5;  // exercises the ziggurat's tail
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.005);
  EXPECT_NEAR(s2 / n, 1.0, 0.005);
  EXPECT_NEAR(s4 / n, 3.0, 0.05);
  EXPECT_NEAR(within1 / double(n), 0.682689, 0.002);
  EXPECT_NEAR(beyond3 / double(n), 0.0026998, 0.0003);
  EXPECT_NEAR(beyond_r / double(n), 0.000465, 0.0001);
}

TEST(RandomStream, ExponentialMomentsAndTail) {
  RandomStream r(13, 0, 0, Purpose::Accept);
  const int n = 1000000;
  double s1 = 0, s2 = 0;
  int beyond1 = 0, beyond3 = 0, beyond8 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.exponential();
    ASSERT_GE(x, 0.0);
    s1 += x;
    s2 += x * x;
    beyond1 += x > 1.0;
    beyond3 += x > 3.0;
    beyond8 += x > 8.0;  // past the ziggurat's r = 7.697: the tail path
  }
  EXPECT_NEAR(s1 / n, 1.0, 0.005);
  EXPECT_NEAR(s2 / n, 2.0, 0.02);
  EXPECT_NEAR(beyond1 / double(n), std::exp(-1.0), 0.002);
  EXPECT_NEAR(beyond3 / double(n), std::exp(-3.0), 0.0007);
  EXPECT_NEAR(beyond8 / double(n), std::exp(-8.0), 0.0001);
}

TEST(RandomStream, NormalHistogramMatchesDensity) {
  // Chi-square-like check on 40 bins over [-4, 4].
  RandomStream r(12, 0, 0, Purpose::Proposal);
  const int n = 400000, bins = 40;
  std::vector<int> h(bins, 0);
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    if (x >= -4 && x < 4) ++h[static_cast<int>((x + 4) / 8 * bins)];
  }
  double chi2 = 0;
  for (int b = 0; b < bins; ++b) {
    const double lo = -4 + 8.0 * b / bins, hi = lo + 8.0 / bins;
    const double p = 0.5 * (std::erf(hi / std::sqrt(2.0)) - std::erf(lo / std::sqrt(2.0)));
    const double expected = p * n;
    if (expected > 5) chi2 += (h[b] - expected) * (h[b] - expected) / expected;
  }
  EXPECT_LT(chi2, 80.0);  // ~40 degrees of freedom; a broken table gives thousands
}

}  // namespace
}  // namespace grf
