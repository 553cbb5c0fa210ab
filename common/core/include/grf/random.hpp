// Counter-keyed random streams: every draw of a run is a pure function of
// (run seed, robot, step, purpose, extra), so runs repeat bit for bit whatever the
// number of threads or processes and whatever order robots are processed in.
#pragma once

#include <bit>
#include <cstdint>

namespace grf {

// Ziggurat tables for the standard normal, 128 layers (Marsaglia & Tsang 2000), built in
// random.cpp: x[0] is the base strip's width, x[1] = r, x[128] = 0; f[i] = exp(-x[i]^2 / 2);
// ratio[i] = x[i+1] / x[i] bounds the fast accept.
struct ZigguratTables {
  double x[129];
  double f[129];
  double ratio[128];
};
extern const ZigguratTables kZiggurat;

// Ziggurat tables for the standard exponential, 256 layers, same layout.
struct ExponentialZigguratTables {
  double x[257];
  double f[257];
  double ratio[256];
};
extern const ExponentialZigguratTables kExponentialZiggurat;

enum class Purpose : std::uint32_t {
  InitialState = 1,
  Proposal = 2,
  Accept = 3,
  NoiseObservation = 4,  // extra = observed robot id
  NoiseRobot = 5,
  Emulator = 6,          // grf-robot-emu: extra unused; the step is the capture number
  PsoInitialMemory = 7,  // pso-orca: the random initial otherMem (step 0)
  PsoStep = 8,           // pso-orca: a step's lattice draws (glibc rand() in the published code)
  PublishedSeeds = 20,   // sampler.proposal published: the chain's two engine seeds
};

// xoshiro256++ seeded by mixing the key through SplitMix64.
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t robot, std::uint64_t step, Purpose purpose, std::uint64_t extra = 0);
  // A stream from a state already mixed from a key (the batch draws' fallback stream).
  static RandomStream fromState(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3) {
    RandomStream r;
    r.s_[0] = s0;
    r.s_[1] = s1;
    r.s_[2] = s2;
    r.s_[3] = s3;
    return r;
  }

  std::uint64_t nextU64() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal (ziggurat, 128 layers): inline fast path, about 99 % of draws.
  double normal() {
    const std::uint64_t bits = nextU64();
    const unsigned layer = static_cast<unsigned>(bits & 0x7f);
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < kZiggurat.ratio[layer]) {
      // The sign from bit 7, without a branch (it would be mispredicted half the time).
      return std::bit_cast<double>(std::bit_cast<std::uint64_t>(u * kZiggurat.x[layer]) ^ ((bits & 0x80) << 56));
    }
    return normalSlow(layer, (bits & 0x80) != 0, u);
  }

  // Standard exponential (ziggurat, 256 layers): P(X > x) = exp(-x).
  double exponential() {
    const std::uint64_t bits = nextU64();
    const unsigned layer = static_cast<unsigned>(bits & 0xff);
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < kExponentialZiggurat.ratio[layer]) return u * kExponentialZiggurat.x[layer];
    return exponentialSlow(layer, u);
  }

 private:
  RandomStream() = default;
  double normalSlow(unsigned layer, bool negative, double u);
  double exponentialSlow(unsigned layer, double u);
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace grf
