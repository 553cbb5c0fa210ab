#include "grf/published_draws.hpp"

#include <cmath>

#include "grf/random.hpp"

namespace grf {

double canonical53(MinStdRand0& engine) {
  // The library's arithmetic, operation for operation: the sum and the scale are doubles, the
  // scale's product is taken in long double and rounded.
  const long double range = 2147483646.0L;  // max - min + 1
  double sum = 0.0;
  double scale = 1.0;
  for (int k = 0; k < 2; ++k) {
    sum += static_cast<double>(engine() - 1) * scale;
    scale = static_cast<double>(static_cast<long double>(scale) * range);
  }
  const double u = sum / scale;
  return u >= 1.0 ? std::nextafter(1.0, 0.0) : u;
}

double freshNormal(MinStdRand0& engine, double mean, double stddev) {
  double x, y, r2;
  do {
    x = 2.0 * canonical53(engine) - 1.0;
    y = 2.0 * canonical53(engine) - 1.0;
    r2 = x * x + y * y;
  } while (r2 > 1.0 || r2 == 0.0);
  const double mult = std::sqrt(-2.0 * std::log(r2) / r2);
  // The distribution returns y * mult and saves x * mult, which a fresh one never uses.
  return y * mult * stddev + mean;
}

PublishedEngines publishedEngines(std::uint64_t run_seed, std::uint64_t robot, std::uint64_t step) {
  RandomStream rs(run_seed, robot, step, Purpose::PublishedSeeds);
  const std::uint32_t clock_ns = static_cast<std::uint32_t>(rs.nextU64() >> 32);
  std::uint64_t pick = rs.nextU64() % 1000;
  std::uint32_t gap = kSeedGaps[0].ns;
  for (const SeedGap& g : kSeedGaps) {
    if (pick < g.per_mille) {
      gap = g.ns;
      break;
    }
    pick -= g.per_mille;
  }
  // The second read, kept in 32 bits too (it wraps with the first).
  const std::uint32_t clock_y = clock_ns + gap;
  return {MinStdRand0(clock_ns), MinStdRand0(clock_y), gap};
}

}  // namespace grf
