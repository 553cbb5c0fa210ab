// sampler.proposal: published: the emulated engine, uniforms and normals are those of
// libstdc++, and the chain's first x/y offsets are as dependent as the published code's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "grf/published_draws.hpp"
#include "grf/random_lanes.hpp"
#include "grf/sampler.hpp"

namespace grf {
namespace {

TEST(PublishedDraws, EngineIsMinstdRand0) {
  for (std::uint64_t seed : {0ull, 1ull, 2147483647ull, 1765432198765432101ull, 123456789ull}) {
    MinStdRand0 mine(seed);
    std::minstd_rand0 std_engine(static_cast<std::minstd_rand0::result_type>(seed));
    for (int i = 0; i < 10000; ++i) ASSERT_EQ(mine(), std_engine()) << seed << " at " << i;
  }
}

#if defined(__GLIBCXX__)
// The standard fixes the engine; generate_canonical's and normal_distribution's arithmetic are
// the library's: these compare with the library the published code was built with (libstdc++).
TEST(PublishedDraws, UniformsAndNormalsAreLibstdcxxs) {
  for (std::uint64_t seed : {17ull, 1765432198765432101ull, 99ull}) {
    MinStdRand0 mine(seed);
    std::minstd_rand0 std_engine(static_cast<std::minstd_rand0::result_type>(seed));
    for (int i = 0; i < 5000; ++i) {
      const double a = canonical53(mine);
      const double b = std::generate_canonical<double, 53>(std_engine);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << i;
    }
    for (int i = 0; i < 5000; ++i) {
      const double a = freshNormal(mine, 0.3, 0.2);
      std::normal_distribution<double> fresh(0.3, 0.2);
      const double b = fresh(std_engine);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << i;
    }
  }
}
#endif

TEST(PublishedDraws, EnginesAreSeededAFewTensOfNanosecondsApartAndRepeat) {
  for (std::uint64_t step = 0; step < 200; ++step) {
    PublishedEngines a = publishedEngines(3, 7, step), b = publishedEngines(3, 7, step);
    ASSERT_GE(a.seed_gap, 20u);
    ASSERT_LE(a.seed_gap, 41u);
    for (int i = 0; i < 8; ++i) ASSERT_EQ(a.x(), b.x());
  }
}

// A 10 x 10 chi-square of independence between proposal k's x and y offsets over chains
// (each offset through its normal CDF into tenths): about 81 when independent.
double independenceChi2(bool published, int proposal, int chains) {
  std::vector<double> cells(100, 0.0);
  const auto tenth = [](double z) {
    const int t = static_cast<int>(5.0 * std::erfc(-z / std::sqrt(2.0)));
    return std::min(9, std::max(0, t));
  };
  std::vector<double> normals(2 * static_cast<std::size_t>(proposal));
  for (int c = 0; c < chains; ++c) {
    double zx = 0, zy = 0;
    if (published) {
      PublishedEngines e =
          publishedEngines(1, static_cast<std::uint64_t>(c % 150), static_cast<std::uint64_t>(c / 150));
      for (int k = 1; k <= proposal; ++k) {
        zx = freshNormal(e.x, 0.0, 1.0);
        zy = freshNormal(e.y, 0.0, 1.0);
      }
    } else {
      drawNormals({1, static_cast<std::uint64_t>(c % 150), static_cast<std::uint64_t>(c / 150), Purpose::Proposal},
                  normals.data(), normals.size());
      zx = normals[normals.size() - 2];
      zy = normals[normals.size() - 1];
    }
    cells[static_cast<std::size_t>(10 * tenth(zx) + tenth(zy))] += 1.0;
  }
  std::vector<double> rows(10, 0.0), cols(10, 0.0);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) rows[i] += cells[10 * i + j], cols[j] += cells[10 * i + j];
  double chi2 = 0.0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double e = rows[i] * cols[j] / chains;
      chi2 += (cells[10 * i + j] - e) * (cells[10 * i + j] - e) / e;
    }
  return chi2;
}

TEST(PublishedDraws, FirstOffsetsOfAChainAreDependentAndTheKeyedOnesAreNot) {
  const int chains = 20000;
  // The oracle found 4200-5300 for proposals 1-3 (its number of chains not stated);
  // with 20 000 chains the emulation gives about 890 for each of them.
  for (int k : {1, 2, 3}) {
    EXPECT_GT(independenceChi2(true, k, chains), 500.0) << "proposal " << k;
    // 81 degrees of freedom: the 99.99 % point is about 140.
    EXPECT_LT(independenceChi2(false, k, chains), 140.0) << "proposal " << k;
  }
}

TEST(PublishedDraws, SamplerWithPublishedProposalsRepeatsAndDiffers) {
  ModelParams mp;
  SamplerParams published, normal;
  published.proposal = ProposalDraws::Published;
  Neighbourhood nb;
  nb.self_id = 4;
  nb.step = 12;
  nb.own_velocity = {0.3, -0.2};
  nb.neighbours.push_back({1, 0, {0.2, 0.1}, {0.0, 0.1}});
  GrfSampler a(mp, published, 9), b(mp, published, 9), c(mp, normal, 9);
  const Vec2 va = a.nextVelocity(nb), vb = b.nextVelocity(nb), vc = c.nextVelocity(nb);
  EXPECT_EQ(va.x, vb.x);
  EXPECT_EQ(va.y, vb.y);
  EXPECT_TRUE(va.x != vc.x || va.y != vc.y);
}

}  // namespace
}  // namespace grf
