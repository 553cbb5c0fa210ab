// Batches of normal and exponential draws from a counter-keyed stream, eight lanes at a time:
// eight interleaved xoshiro256++ generators seeded from the key (seed, robot, step, purpose,
// extra) by SplitMix64, and the ziggurats of random.hpp with their fast paths evaluated for
// all lanes at once. Only integer operations, exactly rounded + * and compares run in the lane
// loops, so every instruction set gives the same bits; the rare slow path (about 1 draw in
// 100) finishes the rejected draw in scalar code from a fallback stream keyed like the batch.
// The sampler draws its proposals and accept variates this way (grf-model.md, "Sampling").
#pragma once

#include <cstddef>
#include <cstdint>

#include "grf/random.hpp"

namespace grf {

struct StreamKey {
  std::uint64_t seed = 0;
  std::uint64_t robot = 0;
  std::uint64_t step = 0;
  Purpose purpose = Purpose::Proposal;
  std::uint64_t extra = 0;
};

// Which code computes the lanes: the fastest this CPU has (AVX-512, else AVX2, else
// portable), the AVX2 one (portable where the CPU lacks AVX2), or the portable one every CPU
// runs. All give the same bits; Avx2 and Portable are there to test that.
enum class LanePath { Fastest, Avx2, Portable };

// How a draw that fails the fast test decides its wedge: from the shape's chord and tangent
// over the layer where they decide it, else from the shape (an exp); or from the shape always.
// Both give the same bits; Exp is there to test that.
enum class WedgeTest { Bounds, Exp };

// Draws come in rounds of this many (one per lane): asking for a whole number of rounds saves
// the scalar code of a partial last round, and costs nothing else.
inline constexpr std::size_t kDrawRound = 8;

// out[0..n) = standard normal draws of the keyed batch stream (the same n from the same key
// always give the same values; a longer batch extends a shorter one).
void drawNormals(const StreamKey& key, double* out, std::size_t n, LanePath path = LanePath::Fastest,
                 WedgeTest wedge = WedgeTest::Bounds);

// out[0..n) = standard exponential draws (P(X > x) = exp(-x)), likewise.
void drawExponentials(const StreamKey& key, double* out, std::size_t n, LanePath path = LanePath::Fastest,
                      WedgeTest wedge = WedgeTest::Bounds);

}  // namespace grf
