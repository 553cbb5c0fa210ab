// An emulation of how the published GRF code (verlab/2021-icra-grf-swarm) draws its
// proposals, for `sampler.proposal: published`. Per chain (one robot, one step) it makes two
// std::minstd_rand0 engines, x's and y's, seeded from the system clock's nanoseconds a few
// tens of nanoseconds apart, and takes every offset through a fresh std::normal_distribution
// (libstdc++: Marsaglia's polar method on generate_canonical<double, 53> uniforms, the saved
// second value thrown away with the distribution). Nearby seeds make the first offsets of a
// chain strongly dependent (the engines' first outputs differ by 16807 g mod m).
//
// The published code keeps each clock read in an `unsigned` (32 bits). Here the clock is the
// run's keyed stream: x's seed is a 32-bit value drawn for (seed, robot, step), and y's seed
// is it plus a gap drawn from the gaps measured on this machine between the two reads, with
// the published statements in between (tests/bench/published_seed_gap.cpp prints them; 86 %
// are 29-31 ns), so runs repeat bit for bit. The engine, generate_canonical and the polar
// method are written out as libstdc++ 12 computes them, so the draws do not depend on the
// standard library at hand (its normal_distribution is implementation-defined).
#pragma once

#include <cstdint>

namespace grf {

// std::minstd_rand0: x <- 16807 x mod (2^31 - 1), seeded with s mod m (0 becomes 1).
class MinStdRand0 {
 public:
  static constexpr std::uint64_t kModulus = 2147483647;
  explicit MinStdRand0(std::uint64_t seed) : x_(seed % kModulus == 0 ? 1 : seed % kModulus) {}
  std::uint64_t operator()() {
    x_ = x_ * 16807 % kModulus;
    return x_;
  }

 private:
  std::uint64_t x_;
};

// generate_canonical<double, 53>(engine) as libstdc++ computes it for minstd_rand0 (range
// 2^31 - 2: two outputs, the second the high part).
double canonical53(MinStdRand0& engine);

// One value of a fresh std::normal_distribution<double>(mean, stddev) on `engine`.
double freshNormal(MinStdRand0& engine, double mean, double stddev);

// The two engines of one chain, seeded as described above.
struct PublishedEngines {
  MinStdRand0 x;
  MinStdRand0 y;
  std::uint64_t seed_gap;
};
PublishedEngines publishedEngines(std::uint64_t run_seed, std::uint64_t robot, std::uint64_t step);

// The measured gaps (ns) and their weights per mille.
struct SeedGap {
  std::uint32_t ns;
  std::uint32_t per_mille;
};
inline constexpr SeedGap kSeedGaps[] = {{20, 42}, {21, 2}, {29, 168}, {30, 460}, {31, 236}, {40, 85}, {41, 7}};

}  // namespace grf
