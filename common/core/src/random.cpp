#include "grf/random.hpp"

#include <cmath>

namespace grf {
namespace {

// SplitMix64 finaliser: a bijection of 64-bit words with good avalanche.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr int kLayers = 128;
constexpr double kR = 3.442619855899;
constexpr double kV = 9.91256303526217e-3;

double pdf(double t) { return std::exp(-0.5 * t * t); }

ZigguratTables makeZiggurat() {
  ZigguratTables z{};
  z.x[0] = kV / pdf(kR);
  z.x[1] = kR;
  for (int i = 1; i < kLayers - 1; ++i) z.x[i + 1] = std::sqrt(-2.0 * std::log(kV / z.x[i] + pdf(z.x[i])));
  z.x[kLayers] = 0.0;
  for (int i = 0; i <= kLayers; ++i) z.f[i] = pdf(z.x[i]);
  for (int i = 0; i < kLayers; ++i) z.ratio[i] = z.x[i + 1] / z.x[i];
  return z;
}

constexpr int kExpLayers = 256;
constexpr double kExpR = 7.69711747013104972;
constexpr double kExpV = 3.949659822581572e-3;

ExponentialZigguratTables makeExponentialZiggurat() {
  ExponentialZigguratTables z{};
  z.x[0] = kExpV / std::exp(-kExpR);
  z.x[1] = kExpR;
  for (int i = 1; i < kExpLayers - 1; ++i) z.x[i + 1] = -std::log(kExpV / z.x[i] + std::exp(-z.x[i]));
  z.x[kExpLayers] = 0.0;
  for (int i = 0; i <= kExpLayers; ++i) z.f[i] = std::exp(-z.x[i]);
  for (int i = 0; i < kExpLayers; ++i) z.ratio[i] = z.x[i + 1] / z.x[i];
  return z;
}

}  // namespace

const ExponentialZigguratTables kExponentialZiggurat = makeExponentialZiggurat();  // extern in random.hpp
const ZigguratTables kZiggurat = makeZiggurat();                                   // declared extern in random.hpp

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t robot, std::uint64_t step, Purpose purpose,
                           std::uint64_t extra) {
  // Each key part passes through the mixer, so nearby keys give unrelated streams.
  std::uint64_t z = mix(seed + 0x9e3779b97f4a7c15ULL);
  z = mix(z ^ (robot + 0x632be59bd9b4e019ULL));
  z = mix(z ^ (step + 0x85157af5a2f2b3d1ULL));
  z = mix(z ^ (static_cast<std::uint64_t>(purpose) + 0xd6e8feb86659fd93ULL));
  z = mix(z ^ (extra + 0xa0761d6478bd642fULL));
  for (auto& s : s_) {
    z += 0x9e3779b97f4a7c15ULL;
    s = mix(z);
  }
}

double RandomStream::normalSlow(unsigned layer, bool negative, double u) {
  for (;;) {
    if (layer == 0) {
      // Tail beyond r (Marsaglia's method).
      double a, b;
      do {
        a = -std::log(1.0 - uniform()) / kR;
        b = -std::log(1.0 - uniform());
      } while (2.0 * b < a * a);
      const double v = kR + a;
      return negative ? -v : v;
    }
    const double v = u * kZiggurat.x[layer];
    const double y = kZiggurat.f[layer] + uniform() * (kZiggurat.f[layer + 1] - kZiggurat.f[layer]);
    if (y < pdf(v)) return negative ? -v : v;
    // Rejected: a fresh draw, through the fast path first.
    const std::uint64_t bits = nextU64();
    layer = static_cast<unsigned>(bits & 0x7f);
    negative = (bits & 0x80) != 0;
    u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < kZiggurat.ratio[layer]) {
      const double w = u * kZiggurat.x[layer];
      return negative ? -w : w;
    }
  }
}

double RandomStream::exponentialSlow(unsigned layer, double u) {
  const ExponentialZigguratTables& z = kExponentialZiggurat;
  double offset = 0.0;
  for (;;) {
    if (layer == 0) {
      // The tail beyond r is r plus another exponential (memorylessness).
      offset += kExpR;
    } else {
      const double v = u * z.x[layer];
      const double y = z.f[layer] + uniform() * (z.f[layer + 1] - z.f[layer]);
      if (y < std::exp(-v)) return offset + v;
    }
    const std::uint64_t bits = nextU64();
    layer = static_cast<unsigned>(bits & 0xff);
    u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < z.ratio[layer]) return offset + u * z.x[layer];
  }
}

}  // namespace grf
