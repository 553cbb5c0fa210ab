// Batch draws (random_lanes.hpp): repeatable, the same bits on every code path, prefix-stable,
// and distributed as they should be (moments, a chi-square over equal-probability bins, tails).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "grf/random_lanes.hpp"

namespace grf {
namespace {

using Draw = void (*)(const StreamKey&, double*, std::size_t, LanePath, WedgeTest);

std::vector<double> batch(Draw draw, const StreamKey& key, std::size_t n, LanePath path = LanePath::Fastest,
                          WedgeTest wedge = WedgeTest::Bounds) {
  std::vector<double> v(n);
  draw(key, v.data(), n, path, wedge);
  return v;
}

// Equal-bit comparison: -0 and NaN would slip through ==.
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

TEST(RandomLanes, SameKeySameBatchAndEveryKeyPartMatters) {
  const StreamKey key{7, 3, 100, Purpose::Proposal, 0};
  for (Draw d : {Draw{drawNormals}, Draw{drawExponentials}}) {
    EXPECT_TRUE(sameBits(batch(d, key, 300), batch(d, key, 300)));
    const std::vector<double> base = batch(d, key, 16);
    for (StreamKey other : {StreamKey{8, 3, 100, Purpose::Proposal, 0}, StreamKey{7, 4, 100, Purpose::Proposal, 0},
                            StreamKey{7, 3, 101, Purpose::Proposal, 0}, StreamKey{7, 3, 100, Purpose::Accept, 0},
                            StreamKey{7, 3, 100, Purpose::Proposal, 1}, StreamKey{7, 100, 3, Purpose::Proposal, 0}}) {
      EXPECT_FALSE(sameBits(base, batch(d, other, 16)));
    }
  }
}

// Every length from 0 to past two chunks (512 draws), partial rounds and slow draws included.
TEST(RandomLanes, ALongerBatchExtendsAShorterOne) {
  for (Draw d : {Draw{drawNormals}, Draw{drawExponentials}}) {
    const StreamKey key{11, 5, 42, Purpose::Accept, 0};
    const std::vector<double> whole = batch(d, key, 1100);
    for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 37u, 200u, 511u, 512u, 513u, 1099u}) {
      const std::vector<double> part = batch(d, key, n);
      EXPECT_TRUE(sameBits(part, std::vector<double>(whole.begin(), whole.begin() + static_cast<long>(n)))) << n;
    }
  }
}

// The AVX-512, AVX2 and portable rounds give the same bits (on a CPU without one of them the
// path falls back to the next, and the test still checks repeatability). 1000 batches of 203
// draws take each path through about 2000 slow draws.
TEST(RandomLanes, EveryCodePathGivesTheSameBits) {
  for (Draw d : {Draw{drawNormals}, Draw{drawExponentials}}) {
    for (std::uint64_t robot = 0; robot < 1000; ++robot) {
      const StreamKey key{3, robot, 9, Purpose::Proposal, 0};
      const std::vector<double> portable = batch(d, key, 203, LanePath::Portable);
      ASSERT_TRUE(sameBits(batch(d, key, 203, LanePath::Fastest), portable)) << robot;
      ASSERT_TRUE(sameBits(batch(d, key, 203, LanePath::Avx2), portable)) << robot;
    }
  }
}

// The wedges decided from chord and tangent give what the shape itself gives, on every slow
// draw of 20 000 batches of 512 (about 50 000 slow draws of each kind, from every layer's
// wedge many times over).
TEST(RandomLanes, WedgeBoundsDecideAsTheShapeDoes) {
  for (Draw d : {Draw{drawNormals}, Draw{drawExponentials}}) {
    for (std::uint64_t robot = 0; robot < 20000; ++robot) {
      const StreamKey key{21, robot, 4, Purpose::Accept, 0};
      ASSERT_TRUE(sameBits(batch(d, key, 512, LanePath::Fastest, WedgeTest::Bounds),
                           batch(d, key, 512, LanePath::Fastest, WedgeTest::Exp)))
          << robot;
    }
  }
}

struct Moments {
  double mean = 0, var = 0, skew = 0, kurt = 0;
  double chi2 = 0;  // over 40 bins of equal probability under `cdf`
  double beyond = 0;
};

template <typename Cdf>
Moments moments(Draw d, Purpose purpose, std::size_t batches, std::size_t size, Cdf cdf, double tail_at) {
  constexpr int kBins = 40;
  std::vector<double> bins(kBins, 0.0), v(size);
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, beyond = 0;
  for (std::size_t b = 0; b < batches; ++b) {
    d({5, b, 17, purpose, 0}, v.data(), size, LanePath::Fastest, WedgeTest::Bounds);
    for (double x : v) {
      s1 += x;
      s2 += x * x;
      s3 += x * x * x;
      s4 += x * x * x * x;
      beyond += std::fabs(x) > tail_at ? 1.0 : 0.0;
      const int bin = std::min(kBins - 1, static_cast<int>(cdf(x) * kBins));
      bins[static_cast<std::size_t>(bin)] += 1.0;
    }
  }
  const double n = static_cast<double>(batches * size);
  Moments m;
  m.mean = s1 / n;
  m.var = s2 / n - m.mean * m.mean;
  m.skew = s3 / n;
  m.kurt = s4 / n;
  for (double c : bins) m.chi2 += (c - n / kBins) * (c - n / kBins) / (n / kBins);
  m.beyond = beyond / n;
  return m;
}

// 2e6 draws each, fixed keys: the bounds are 5 standard errors (the chi-square's: 39 degrees
// of freedom, 99.99 % point about 80), so the test fails only on a real bias.
TEST(RandomLanes, NormalsAreStandardNormal) {
  const auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const Moments m = moments(drawNormals, Purpose::Proposal, 10000, 200, phi, 3.0);
  const double n = 2e6;
  EXPECT_NEAR(m.mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(m.var, 1.0, 5 * std::sqrt(2 / n));
  EXPECT_NEAR(m.skew, 0.0, 5 * std::sqrt(15 / n));
  EXPECT_NEAR(m.kurt, 3.0, 5 * std::sqrt(96 / n));
  EXPECT_LT(m.chi2, 80.0);
  // P(|X| > 3) = 0.0027: the tails beyond the base strip (r = 4.04) come from the slow path.
  EXPECT_NEAR(m.beyond, 0.0026998, 5 * std::sqrt(0.0027 / n));
}

TEST(RandomLanes, ExponentialsAreStandardExponential) {
  const auto cdf = [](double x) { return 1.0 - std::exp(-x); };
  const Moments m = moments(drawExponentials, Purpose::Accept, 20000, 100, cdf, 5.0);
  const double n = 2e6;
  EXPECT_NEAR(m.mean, 1.0, 5 / std::sqrt(n));
  EXPECT_NEAR(m.var, 1.0, 5 * std::sqrt(8 / n));
  EXPECT_LT(m.chi2, 80.0);
  EXPECT_NEAR(m.beyond, std::exp(-5.0), 5 * std::sqrt(std::exp(-5.0) / n));
  const std::vector<double> v = batch(drawExponentials, {1, 2, 3, Purpose::Accept, 0}, 100000);
  for (double x : v) ASSERT_GE(x, 0.0);
}

}  // namespace
}  // namespace grf
